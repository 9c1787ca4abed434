// Zhang's calibration from checkerboard views (OpenCV calib3d), and the
// metric scale of the running plane from one view of the board held in it.
// Host (offline) build only.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "algo/core/status.hpp"
#include "app/calibrate/camera_calibration.hpp"

namespace stridecam {

struct BoardSpec {
  int cols = 9, rows = 6;  // inner corners
  double square_mm = 0;
};

inline constexpr int kMinCalibrationViews = 3;
// A larger RMS reprojection error means the views disagree (a moved lens, a
// bent board, a wrong square count): the result would mislead.
inline constexpr double kMaxReprojectionErrorPx = 2.0;

struct CalibrationRun {
  CameraCalibration calibration;
  std::vector<std::string> unusable;  // images without a findable board
};

// plane_image empty: no plane scale.
Result<CalibrationRun> calibrate_from_images(std::span<const std::string> images,
                                             const BoardSpec& board,
                                             const std::string& plane_image);

}  // namespace stridecam
