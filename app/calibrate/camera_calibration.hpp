// A camera's calibration as `stridecam calibrate` writes it and `analyze
// --calibration` reads it: pinhole intrinsics with Brown-Conrady distortion
// (OpenCV's k1 k2 p1 p2 k3, Zhang 2000), the reprojection error it was
// obtained with, and the metric scale of the running plane in the
// undistorted image (from a board held in that plane). A small text file:
//
//   stridecam-calibration 1
//   image_size 1280 720
//   camera_matrix 1000.5 1001.2 640.3 360.1     (fx fy cx cy, pixels)
//   distortion -0.21 0.05 0.0001 -0.0002 0      (k1 k2 p1 p2 k3)
//   reprojection_error_px 0.18
//   views 14
//   board 9 6 25                                (inner corners, square mm)
//   plane_px_per_m 412.6                        (optional)
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "algo/core/status.hpp"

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

std::string format_calibration(const CameraCalibration& calibration);
// `name` is used in messages ("calibration file 'cam.txt' ...").
Result<CameraCalibration> parse_calibration(std::string_view text, const std::string& name);
Result<CameraCalibration> load_calibration(const std::string& path);
// Writes through AtomicFile: the file appears complete or not at all.
Status save_calibration(const CameraCalibration& calibration, const std::string& path);

// Undistorted pixel position of a distorted one (iterative inversion of the
// distortion model, as cv::undistortPoints with P = the camera matrix).
// Where the lens images the point an ideal pinhole would put at (x, y).
void distort_pixel(const CameraCalibration& c, double x_px, double y_px, double* dx_px,
                   double* dy_px);
void undistort_pixel(const CameraCalibration& c, double x_px, double y_px, double* ux_px,
                     double* uy_px);

}  // namespace stridecam
