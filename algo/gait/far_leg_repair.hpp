// The far leg from the near one, half a stride away (offline). A side view
// shows the far leg smaller, darker and half hidden behind the near one: where
// it matches the background the tracker loses it for part of every stride,
// while the near leg stays tracked. Running is close to symmetric (the two
// legs of a real treadmill trial follow each other half a stride apart with
// r 0.99 or more), so the near leg half a stride before and after is a
// prediction of the far leg. A far segment that strays far from that
// prediction, where the near leg agrees with itself a stride apart, takes the
// prediction instead. The near leg is never changed: it is the better seen.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "algo/body/body_angles.hpp"
#include "algo/core/status.hpp"

namespace stridecam {

struct FarLegRepairConfig {
  // The stride period is searched between these (running: about 0.6-0.8 s).
  double min_period_s = 0.4;
  double max_period_s = 2.0;
  // The thighs' autocorrelation at the period must reach this, or the clip
  // is not periodic enough to predict from (walking on and off, a warm-up).
  double min_periodicity = 0.5;
  // A far segment is replaced when it is more than this off the prediction...
  float max_deviation_deg = 30.0F;
  // ...and the near leg half a stride before and after agree within this.
  float max_disagreement_deg = 30.0F;
};

struct FarLegRepair {
  int period_frames = 0;  // 0: no period found, nothing repaired
  int repaired_frames = 0;
  int repaired_segments = 0;
};

// One leg's thigh, shank and foot angles.
struct LegAngles {
  float thigh_deg = 0, shank_deg = 0, foot_deg = 0;
};
inline LegAngles leg_angles_of(const SegmentAngles& a, int side) {
  return {a.thigh_deg[side], a.shank_deg[side], a.foot_deg[side]};
}

// The rule for one frame, shared by repair_far_leg and the live repair:
// `a` and `b` are the near leg at the far one's phase, a stride apart. Each
// far segment more than max_deviation_deg off their mean, where they agree
// within max_disagreement_deg, takes the mean; a repaired pose outside the
// range of motion is undone. Returns the segments changed (0-3).
int repair_far_leg_frame(SegmentAngles& now, const LegAngles& a, const LegAngles& b, Side near_side,
                         const FarLegRepairConfig& config);

// The stride period in frames from both thighs' autocorrelation over the
// valid frames, or none when the series is too short or not periodic.
std::optional<int> stride_period_frames(std::span<const SegmentAngles> angles,
                                        std::span<const std::uint8_t> valid, double fps,
                                        const FarLegRepairConfig& config = {});

// Repairs the far leg's thigh, shank and foot in `angles` (anatomical sides;
// `near_side` is kRight for a runner facing right). `repaired`, when not
// empty, gets 1 for each frame that changed (sized like `angles`).
Result<FarLegRepair> repair_far_leg(std::span<SegmentAngles> angles,
                                    std::span<const std::uint8_t> valid, Side near_side, double fps,
                                    const FarLegRepairConfig& config = {},
                                    std::span<std::uint8_t> repaired = {});

}  // namespace stridecam
