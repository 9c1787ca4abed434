// The live stream's smoothing of all eight segment angles: one
// FixedLagSmoother per angle, the same cutoff as the offline analysis, a
// fixed lag (kLiveSmoothingLagS). push() returns the frame `lag` frames
// older, smoothed, and never allocates; angles are unwrapped on the way in
// and the smoothed ones wrapped to (-180, 180] on the way out. A smoothed
// frame whose joints leave the range of motion comes out invalid.
#pragma once

#include <array>
#include <cstdint>

#include "algo/body/body_angles.hpp"
#include "algo/core/status.hpp"
#include "algo/gait/fixed_lag_smoother.hpp"

namespace stridecam {

struct LiveSmoothedFrame {
  bool valid = false;
  std::int64_t frame = -1;  // which input frame this is (push count - 1 - lag)
  SegmentAngles angles;
};

class LiveAngleSmoother {
 public:
  // cutoff_hz <= 0 and lag < 0 take the measured defaults (gait_defaults.hpp).
  Status configure(double fps, double cutoff_hz = 0, int lag_frames = -1);
  void reset();
  LiveSmoothedFrame push(bool valid, const SegmentAngles& angles);
  int lag_frames() const { return channels_[0].lag(); }
  std::int64_t out_of_range_frames() const { return out_of_range_frames_; }

 private:
  static constexpr int kChannels = 8;
  std::array<FixedLagSmoother, kChannels> channels_{};
  std::array<double, kChannels> previous_{};  // for unwrapping
  bool have_previous_ = false;
  std::int64_t pushed_ = 0;
  std::int64_t out_of_range_frames_ = 0;
};

}  // namespace stridecam
