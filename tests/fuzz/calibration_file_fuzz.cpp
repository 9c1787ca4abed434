// Fuzz target: the camera calibration file (`analyze --calibration`).
// Invariants: no crash; a file that parses formats back into text that parses
// to the very same doubles (so formats to the same text), and undistorting a
// pixel never crashes.
#include <cstdint>
#include <string>
#include <string_view>

#include "app/calibrate/camera_calibration.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using stridecam::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = stridecam::parse_calibration(text, "fuzz.txt");
  if (!parsed) return 0;
  const stridecam::CameraCalibration& c = parsed.value();
  const std::string formatted = stridecam::format_calibration(c);
  auto again = stridecam::parse_calibration(formatted, "formatted");
  require(again.is_ok());
  require(again->width_px == c.width_px && again->height_px == c.height_px);
  require(again->board_cols == c.board_cols && again->views == c.views);
  require(again->plane_px_per_m == c.plane_px_per_m);
  require(again->fx == c.fx && again->fy == c.fy && again->k1 == c.k1 && again->p2 == c.p2);
  require(stridecam::format_calibration(again.value()) == formatted);
  double x = 0, y = 0;
  stridecam::undistort_pixel(c, 0.0, 0.0, &x, &y);
  stridecam::undistort_pixel(c, c.width_px - 1.0, c.height_px - 1.0, &x, &y);
  stridecam::distort_pixel(c, c.cx, c.cy, &x, &y);
  return 0;
}
