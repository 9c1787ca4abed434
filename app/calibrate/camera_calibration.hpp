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

#include <string>
#include <string_view>

#include "algo/core/status.hpp"
#include "algo/lens/lens_model.hpp"

namespace stridecam {

std::string format_calibration(const CameraCalibration& calibration);
// `name` is used in messages ("calibration file 'cam.txt' ...").
Result<CameraCalibration> parse_calibration(std::string_view text, const std::string& name);
Result<CameraCalibration> load_calibration(const std::string& path);
// Writes through AtomicFile: the file appears complete or not at all.
Status save_calibration(const CameraCalibration& calibration, const std::string& path);

}  // namespace stridecam
