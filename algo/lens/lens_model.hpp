// The camera's lens as a calibration measured it: pinhole intrinsics with
// Brown-Conrady distortion (OpenCV's k1 k2 p1 p2 k3, Zhang 2000), the
// reprojection error it was obtained with, and the metric scale of the
// running plane in the undistorted image (from a board held in that plane).
// The file that holds it is app/calibrate/camera_calibration.hpp's.
#pragma once

#include <optional>

namespace stridecam {

struct CameraCalibration {
  int width_px = 0, height_px = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  double reprojection_error_px = 0;
  int views = 0;
  int board_cols = 0, board_rows = 0;
  double square_mm = 0;
  std::optional<double> plane_px_per_m;
};

// Where the lens images the point an ideal pinhole would put at (x, y).
void distort_pixel(const CameraCalibration& c, double x_px, double y_px, double* dx_px,
                   double* dy_px);
// Undistorted pixel position of a distorted one (iterative inversion of the
// distortion model, as cv::undistortPoints with P = the camera matrix).
void undistort_pixel(const CameraCalibration& c, double x_px, double y_px, double* ux_px,
                     double* uy_px);

}  // namespace stridecam
