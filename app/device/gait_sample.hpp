// What the live gait detector takes from a FrameResult: sensor time, the
// camera's frame number and, when tracked, each foot's heel and ball (from
// the heel and toe landmarks). Shared by the device pipeline and `replay`.
#pragma once

#include "algo/gait/live_gait_detector.hpp"
#include "app/device/frame_processor.hpp"

namespace stridecam::device {

inline LiveGaitSample gait_sample_from(const FrameResult& r) {
  LiveGaitSample sample;
  sample.time_s = static_cast<double>(r.timestamp_ns) * 1e-9;
  sample.frame = static_cast<double>(r.sequence);
  sample.valid = r.valid;
  if (!r.valid) return sample;
  for (int side = 0; side < 2; ++side) {
    const Point2f& heel = r.joints_px[index_of(Landmark::kRightHeel) + side];
    const Point2f& toe = r.joints_px[index_of(Landmark::kRightToe) + side];
    sample.feet[side] = foot_points(heel.x, heel.y, toe.x, toe.y);
  }
  return sample;
}

}  // namespace stridecam::device
