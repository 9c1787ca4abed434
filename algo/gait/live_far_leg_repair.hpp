// The far leg from the near one, live (device mode): far_leg_repair.hpp's
// rule made causal. A frame's far segment is predicted from the near one half
// a stride earlier and one and a half strides earlier (the same phase, a
// stride apart: they must agree), and takes the prediction when it strays by
// more than the limit. The stride period is the median of the last three
// strides the live gait detector closed; before the first, nothing changes.
// Fixed memory: configure() sizes a ring of the near leg for the longest
// stride; push() never allocates.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "algo/body/body_angles.hpp"
#include "algo/core/status.hpp"
#include "algo/gait/far_leg_repair.hpp"

namespace stridecam {

class LiveFarLegRepair {
 public:
  Status configure(double fps, const FarLegRepairConfig& config = {});
  void reset();
  // A stride the live detector closed (Stride::stride_time_s).
  void add_stride(double stride_time_s);
  // One frame, in order: remembers its near leg, and repairs its far leg in
  // place. Returns whether any far segment changed.
  bool push(SegmentAngles& angles, bool valid, Side near_side);
  int period_frames() const { return period_frames_; }

 private:
  struct NearLeg {
    bool valid = false;
    LegAngles angles;
  };
  const NearLeg& back(int frames) const;  // the near leg `frames` ago (1 = last frame)
  void update_period();

  double fps_ = 0;
  FarLegRepairConfig config_;
  std::vector<NearLeg> ring_;
  std::size_t next_ = 0;  // where the next frame goes
  std::int64_t pushed_ = 0;
  std::array<double, 3> strides_s_{};
  int stride_count_ = 0;
  int period_frames_ = 0;
};

}  // namespace stridecam
