// From tracked frames to the numbers of the contract's outputs: smoothed,
// gap-filled angles, the belt line, gait events, strides and their summary,
// with the metric scale and belt speed worked out from what the scene offers.
// Nothing is invented: unknown quantities stay NaN and become null in JSON.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "algo/core/math_constants.hpp"
#include "algo/core/status.hpp"
#include "algo/gait/stride_parameters.hpp"
#include "algo/gait/tracked_frame.hpp"

namespace stridecam {

// A note whose remedy is the caller's to name (a command-line flag, a setting).
inline constexpr std::string_view kNoteNoBeltSpeedNorScale =
    "no belt speed: neither given nor measurable without a metric scale";

enum class BeltSpeedSource { kGiven, kEstimated, kNone };
enum class ScaleSource { kCalibration, kSubjectHeight, kNone };

struct GaitAnalysis {
  double fps = 0;
  std::int64_t frames = 0, valid_frames = 0;
  std::vector<SegmentAngles> angles;  // smoothed, per frame, each in (-180, 180]
  std::vector<std::uint8_t> angles_valid;
  // Frames whose smoothed joints left the range of motion: invalid, not clamped.
  std::int64_t out_of_range_frames = 0;
  // The belt's row under the feet's median column (belt_pivot_x_px) and its
  // slope in the image, dy/dx (a rolled camera; belt_slope.hpp): the belt's
  // row at column x is belt_line_y_px + belt_slope * (x - belt_pivot_x_px).
  double belt_line_y_px = 0;
  double belt_slope = 0, belt_pivot_x_px = 0;
  // The camera's roll, degrees (+ when the belt's row grows with x): from the
  // scene's lines (AnalysisScene::scene_slope) when given, else the belt's
  // slope. The segment angles are levelled by it.
  double camera_roll_deg = 0;
  double contact_threshold_px = 0;
  double foot_length_px = 0, leg_length_px = 0;
  bool treadmill = true;
  ScaleSource scale_source = ScaleSource::kNone;
  double px_per_m = 0;  // NaN without a scale
  BeltSpeedSource belt_speed_source = BeltSpeedSource::kNone;
  double belt_speed_mps = 0;  // NaN when unknown
  std::vector<GaitEvent> events;
  std::vector<Stride> strides;
  GaitParameters all, side[2];
  std::vector<std::string> notes;  // human sentences for the summary and report
};

// The camera's roll, degrees (+ when the belt's row grows with x).
inline double belt_roll_deg(const GaitAnalysis& a) {
  return a.camera_roll_deg;
}

// Fails (one sentence) when no runner was tracked or not even one step is
// whole. Without a complete stride the parameters come from whole steps
// (GaitParameters::steps, a note says so) and `strides` stays empty.
Result<GaitAnalysis> analyze_gait(std::span<const TrackedFrame> frames, const AnalysisScene& scene);

}  // namespace stridecam
