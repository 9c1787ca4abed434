#include "algo/pipeline/tracked_undistortion.hpp"

#include <cmath>

#include "algo/track/contract_angles.hpp"

namespace stridecam {
namespace {

// b - a, as the shortest turn (the angles' own unwrapping stays untouched).
float turn_deg(float a, float b) {
  return std::remainder(b - a, 360.0F);
}

void shift_angles(const SegmentAngles& before, const SegmentAngles& after, SegmentAngles& out) {
  for (int c = 0; c < kSegmentAngleChannels; ++c)
    segment_angle(out, c) += turn_deg(segment_angle(before, c), segment_angle(after, c));
}

}  // namespace

Status check_calibration_fits(const CameraCalibration& c, int width_px, int height_px) {
  if (width_px == c.width_px && height_px == c.height_px) return Status::ok();
  return Status::error(StatusCode::kInvalidArgument,
                       "the calibration is for %dx%d images but the video is %dx%d", c.width_px,
                       c.height_px, width_px, height_px);
}

void undistort_tracked_frames(const CameraCalibration& c, Facing facing,
                              std::span<TrackedFrame> frames) {
  for (TrackedFrame& f : frames) {
    if (!f.valid) continue;
    const SegmentAngles before = contract_segment_angles(f.joints_px, facing, true);
    undistort_joints(c, f);
    shift_angles(before, contract_segment_angles(f.joints_px, facing, true), f.angles);
  }
}

void undistort_joints(const CameraCalibration& c, TrackedFrame& frame) {
  for (PixelPoint& p : frame.joints_px) {
    double x = 0, y = 0;
    undistort_pixel(c, p.x, p.y, &x, &y);
    p = {static_cast<float>(x), static_cast<float>(y)};
  }
}

PixelPoint distorted_point(const CameraCalibration& c, PixelPoint p) {
  double x = 0, y = 0;
  distort_pixel(c, p.x, p.y, &x, &y);
  return {static_cast<float>(x), static_cast<float>(y)};
}

}  // namespace stridecam
