#include "app/cli/calibrate_command.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "app/calibrate/camera_calibration.hpp"
#include "app/cli/command_table.hpp"
#include "app/cli/exit_codes.hpp"
#include "app/cli/option_parser.hpp"
#if defined(STRIDECAM_OFFLINE_TOOLS)
#include "app/calibrate/board_calibration.hpp"
#endif

namespace stridecam::cli {
namespace {

int fail(int code, std::string_view message) {
  print_error("calibrate", message);
  return code;
}

#if defined(STRIDECAM_OFFLINE_TOOLS)
// COLSxROWS inner corners, 3 to 50 each, in decimal ("9x6").
bool parse_board(const std::string& text, BoardSpec& board) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) return false;
  auto cols = parse_integer("board", text.substr(0, x), 3, 50, "corners");
  auto rows = parse_integer("board", text.substr(x + 1), 3, 50, "corners");
  if (!cols || !rows) return false;
  board.cols = static_cast<int>(cols.value());
  board.rows = static_cast<int>(rows.value());
  return true;
}
#endif

}  // namespace

int run_calibrate_command(int argc, char** argv) {
  auto parsed = parse_options(argc, argv,
                              {{"square", true}, {"out", true}, {"board", true}, {"plane", true}});
  if (!parsed) return fail(kExitUsage, parsed.status().message());
  const ParsedOptions& p = parsed.value();
  if (p.positional.empty()) return fail(kExitUsage, "no checkerboard IMAGES given");
  if (!p.has("square")) return fail(kExitUsage, "no square size given: add --square MM");
  if (!p.has("out") || p.get("out")->empty())
    return fail(kExitUsage, "no output file given: add --out FILE");
  auto square = parse_number("square", *p.get("square"), 1, 1000, "millimetres");
  if (!square) return fail(kExitUsage, square.status().message());
#if defined(STRIDECAM_OFFLINE_TOOLS)
  BoardSpec board;
  board.square_mm = square.value();
  if (auto b = p.get("board"); b && !parse_board(*b, board))
    return fail(kExitUsage, "--board must be COLSxROWS inner corners, e.g. 9x6, not '" + *b + "'");
  auto run = calibrate_from_images(p.positional, board, p.get("plane").value_or(""));
  if (!run) return fail(kExitFailure, run.status().message());
  const CameraCalibration& c = run->calibration;
  if (const std::string why = impossible_calibration_value(c); !why.empty())
    return fail(kExitFailure, "calibration failed: the fit's " + why);
  if (Status s = save_calibration(c, *p.get("out")); !s) return fail(kExitFailure, s.message());
  if (const std::string why = implausible_calibration_fit(c); !why.empty()) {
    print_error("calibrate", "warning: the fit is implausible: " + why +
                                 "; retake the views with the board tilted and filling more "
                                 "of the image");
  }
  for (const std::string& u : run->unusable)
    std::printf("skipped %s\n", u.c_str());
  std::printf(
      "calibrated %dx%d from %d views: fx %.1f fy %.1f px, k1 %.4f k2 %.4f, reprojection "
      "error %.3f px",
      c.width_px, c.height_px, c.views, c.fx, c.fy, c.k1, c.k2, c.reprojection_error_px);
  if (c.plane_px_per_m) std::printf("; running plane %.1f px/m", *c.plane_px_per_m);
  std::printf("\nwritten %s\n", p.get("out")->c_str());
  return kExitOk;
#else
  return fail(kExitFailure,
              "this build has no OpenCV calib3d: calibrate on the host build and copy the file");
#endif
}

}  // namespace stridecam::cli
