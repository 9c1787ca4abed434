// Truth files of a generated clip, as the analysis benchmark needs them:
// joints.csv (pixel positions), angles.csv and events.csv (contract formats),
// summary.json and a few scene.json numbers. Benchmark-side I/O only.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "algo/core/status.hpp"
#include "algo/gait/gait_events.hpp"
#include "algo/gait/tracked_frame.hpp"
#include "app/calibrate/camera_calibration.hpp"

namespace stridecam::bench {

struct AnalysisTruth {
  int width = 0, height = 0;
  double fps = 0, px_per_m = 0, belt_line_y_px = 0, belt_speed_mps = 0, subject_height_m = 0;
  double camera_roll_deg = 0;        // the belt's slope in the image, atan(dy/dx)
  std::vector<TrackedFrame> frames;  // truth joints and truth segment angles
  std::vector<GaitEvent> events;
  std::map<std::string, double> summary;  // the numeric top-level keys of summary.json
  // The generator's lens (scene.json "distortion") when it bends the image:
  // what `stridecam calibrate` would find, as a calibration file holds it.
  std::optional<CameraCalibration> lens;
};

Status load_analysis_truth(const std::filesystem::path& clip_dir, AnalysisTruth* truth);
// The lens of a generated clip (scene.json "distortion"), when it bends the
// image; empty for a pinhole clip or an unreadable scene.json.
std::optional<CameraCalibration> load_scene_lens(const std::filesystem::path& clip_dir);

}  // namespace stridecam::bench
