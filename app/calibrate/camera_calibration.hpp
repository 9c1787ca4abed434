// A camera's calibration as `stridecam calibrate` writes it and `analyze
// --calibration` reads it: pinhole intrinsics with Brown-Conrady distortion
// (OpenCV's k1 k2 p1 p2 k3, Zhang 2000), the reprojection error it was
// obtained with, and the metric scale of the running plane in the
// undistorted image (from a board held in that plane). A small text file,
// each number in the shortest form that reads back to the same double:
//
//   stridecam-calibration 1
//   image_size 1280 720
//   camera_matrix 1000.5 1001.2 640.3 360.1     (fx fy cx cy, pixels)
//   distortion -0.21 0.05 1e-04 -2e-04 0        (k1 k2 p1 p2 k3)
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

// Bounds of a plausible fit for a camera filming a runner beside a treadmill:
// outside them `calibrate` warns (the file is still written: an unusual lens
// far from the belt can be right, and the reprojection error already says
// whether the fit matches the photos).
inline constexpr double kMinPlausibleFovDeg = 20;
inline constexpr double kMaxPlausibleFovDeg = 150;
inline constexpr double kMaxPlausibleK1 = 2;
inline constexpr double kMaxPlausibleK2 = 10;
inline constexpr double kMaxPlausibleK3 = 50;

// The first value no camera can have, as "k1 = 1e+30 is impossible (-1000 to
// 1000)"; empty when every value is possible.
std::string impossible_calibration_value(const CameraCalibration& calibration);
// Why a possible fit is unlikely for this product's cameras ("fx 3508 px on a
// 640 px wide image is a 10-degree field of view ..."); empty when plausible.
std::string implausible_calibration_fit(const CameraCalibration& calibration);

std::string format_calibration(const CameraCalibration& calibration);
// `name` is used in messages ("calibration file 'cam.txt' ...").
Result<CameraCalibration> parse_calibration(std::string_view text, const std::string& name);
Result<CameraCalibration> load_calibration(const std::string& path);
// Writes through AtomicFile: the file appears complete or not at all.
Status save_calibration(const CameraCalibration& calibration, const std::string& path);

}  // namespace stridecam
