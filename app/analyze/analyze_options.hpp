// What `stridecam analyze` was asked to do (contract, section 2).
#pragma once

#include <optional>
#include <string>

#include "algo/body/body_model.hpp"
#include "algo/core/status.hpp"

namespace stridecam {

struct AnalyzeOptions {
  std::string video_path;
  std::string out_dir;
  double fps_override = 0;  // 0: the container's rate
  std::optional<double> subject_height_m;
  std::optional<double> belt_speed_mps;
  std::string calibration_path;
  std::string background_path;
  std::string overlay_path;
  FacingChoice facing = FacingChoice::kAuto;
};

// Parses analyze's command line (argv[0] = "analyze").
Result<AnalyzeOptions> parse_analyze_options(int argc, char** argv);

}  // namespace stridecam
