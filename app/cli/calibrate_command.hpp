// `stridecam calibrate IMAGES... --square MM --out FILE [--board COLSxROWS]
// [--plane IMAGE]`: camera intrinsics and distortion from checkerboard views
// (Zhang), plus the metric scale of the running plane from a board held in it.
#pragma once

namespace stridecam::cli {

inline constexpr const char* kCalibrateSynopsis =
    "IMAGES... --square MM --out FILE [--board COLSxROWS] [--plane IMAGE]";
inline constexpr const char* kCalibrateSummary =
    "camera calibration from checkerboard photos, for analyze --calibration";

int run_calibrate_command(int argc, char** argv);

}  // namespace stridecam::cli
