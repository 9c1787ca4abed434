// What the frame loop hands the gait analysis: per frame, whether the runner
// was tracked, the contract's segment angles and the joints in pixels; and
// what is known about the scene. Sides are anatomical (the tracker's left/
// right resolution already applied), image y grows downwards, and every pixel
// quantity (joints, px_per_m) is in one and the same image's pixels.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "algo/body/body_angles.hpp"
#include "algo/body/body_model.hpp"

namespace stridecam {

// The joints the analysis reads are the body model's landmarks, here with
// anatomical sides (a tracker's landmarks copy over index by index once its
// model sides are mapped to anatomical ones).
using Joint = Landmark;
inline constexpr int kJointCount = kLandmarkCount;

using PixelPoint = Point2f;  // x, y

// A tracked frame whose fit quality is below this is marked in report.html
// and the overlay video (docs/design/tracking.md, "Fit quality").
inline constexpr float kLowFit = 0.6F;

struct TrackedFrame {
  bool valid = false;
  SegmentAngles angles;
  std::array<PixelPoint, kJointCount> joints_px{};  // by Joint, anatomical sides
  float fit = 0;  // the tracker's fit quality in [0, 1] (PoseEstimate::fit); 0 when invalid

  const PixelPoint& joint(Joint j) const { return joints_px[static_cast<int>(j)]; }
  PixelPoint& joint(Joint j) { return joints_px[static_cast<int>(j)]; }
};

struct AnalysisScene {
  double fps = 0;
  int width_px = 0, height_px = 0;
  std::string video_name;                  // for the report's title
  std::optional<double> px_per_m;          // metric scale at the running plane (calibration)
  std::optional<double> subject_height_m;  // scale from the body when px_per_m is absent
  std::optional<double> belt_speed_mps;    // given on the command line
  std::optional<bool> treadmill;           // empty: decided from the hip's travel
  // The slope in the image (dy/dx) of the empty scene's lines along the belt
  // (the segmenter's): the camera's roll, which levels the segment angles.
  // Empty: the belt's slope from the tracked feet (belt_slope.hpp) does.
  std::optional<double> scene_slope;
};

}  // namespace stridecam
