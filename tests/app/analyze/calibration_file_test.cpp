#include "app/calibrate/camera_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <span>
#include <utility>

#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

CameraCalibration example() {
  CameraCalibration c;
  c.width_px = 1280;
  c.height_px = 720;
  c.fx = 1001.5;
  c.fy = 1000.25;
  c.cx = 641.2;
  c.cy = 359.8;
  c.k1 = -0.21;
  c.k2 = 0.051;
  c.p1 = 1e-4;
  c.p2 = -2e-4;
  c.k3 = 0;
  c.reprojection_error_px = 0.183;
  c.views = 14;
  c.board_cols = 9;
  c.board_rows = 6;
  c.square_mm = 25;
  c.plane_px_per_m = 412.625;
  return c;
}

// `text` with its first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

// Each text refused, with the file named and `reason` in the message.
void expect_refusals(std::span<const std::pair<std::string, std::string>> cases) {
  for (const auto& [text, reason] : cases) {
    auto r = parse_calibration(text, "cam.txt");
    ASSERT_FALSE(r.is_ok()) << text;
    EXPECT_EQ(std::string(r.status().message()).rfind("calibration file 'cam.txt' is corrupt", 0),
              0U)
        << r.status().message();
    EXPECT_NE(r.status().message().find(reason), std::string::npos) << r.status().message();
  }
}

TEST(CalibrationFile, RoundTripsThroughItsTextForm) {
  const std::string text = format_calibration(example());
  EXPECT_EQ(text.rfind("stridecam-calibration 1\n", 0), 0U);
  auto back = parse_calibration(text, "cam.txt");
  ASSERT_TRUE(back.is_ok()) << back.status().message();
  EXPECT_EQ(back->width_px, 1280);
  EXPECT_DOUBLE_EQ(back->fx, 1001.5);
  EXPECT_DOUBLE_EQ(back->k1, -0.21);
  EXPECT_EQ(back->views, 14);
  ASSERT_TRUE(back->plane_px_per_m.has_value());
  EXPECT_DOUBLE_EQ(*back->plane_px_per_m, 412.625);
  CameraCalibration no_plane = example();
  no_plane.plane_px_per_m.reset();
  auto b2 = parse_calibration(format_calibration(no_plane), "cam.txt");
  ASSERT_TRUE(b2.is_ok());
  EXPECT_FALSE(b2->plane_px_per_m.has_value());
}

// Found by the fuzzer: a fixed number of decimals rounded possible values
// into impossible ones, so a file `calibrate` wrote was refused on reading.
TEST(CalibrationFile, EveryPossibleValueReadsBackExactly) {
  CameraCalibration tiny_square = example();
  tiny_square.square_mm = 1e-5;  // was written as 0.0000: not above 0
  CameraCalibration tiny_scale = example();
  tiny_scale.plane_px_per_m = 1e-7;  // was written as 0.000000
  CameraCalibration aspect_at_limit = example();
  aspect_at_limit.fx = 1000.0000006;
  aspect_at_limit.fy = aspect_at_limit.fx / 2;  // fy rounded below fx / 2
  CameraCalibration many_digits = example();
  many_digits.k1 = -0.123456789012345;  // was cut to 8 digits
  many_digits.cx = 641.123456789;
  for (const CameraCalibration& c : {tiny_square, tiny_scale, aspect_at_limit, many_digits}) {
    ASSERT_EQ(impossible_calibration_value(c), "");
    const std::string text = format_calibration(c);
    auto back = parse_calibration(text, "cam.txt");
    ASSERT_TRUE(back.is_ok()) << back.status().message() << "\n" << text;
    EXPECT_EQ(back->fx, c.fx) << text;
    EXPECT_EQ(back->fy, c.fy) << text;
    EXPECT_EQ(back->cx, c.cx) << text;
    EXPECT_EQ(back->k1, c.k1) << text;
    EXPECT_EQ(back->square_mm, c.square_mm) << text;
    EXPECT_EQ(back->plane_px_per_m, c.plane_px_per_m) << text;
    EXPECT_EQ(format_calibration(back.value()), text);
  }
}

TEST(CalibrationFile, CorruptFilesAreRejectedWithTheReason) {
  const std::string good = format_calibration(example());
  auto replace = [&](const std::string& from, const std::string& to) {
    return replaced(good, from, to);
  };
  const std::pair<std::string, std::string> cases[] = {
      {"", "does not start with"},
      {"\x89PNG\r\n\x1a\n....", "does not start with"},
      {replace("camera_matrix", "kamera_matrix"), "unknown entry 'kamera_matrix'"},
      {replace("distortion -0.21", "distortion"), "'distortion' needs 5 numbers"},
      {replace("views 14", "views many"), "'views' needs 1 numbers"},
      {replace("image_size 1280 720\n", ""), "'image_size' is missing"},
      {replace("camera_matrix 1001.5", "camera_matrix -1001.5"),
       "fx = -1001.5 px is impossible (25.6 to 128000 px)"},
      {replace("camera_matrix 1001.5", "camera_matrix nan"), "'camera_matrix' needs 4"},
      {good + "views 3\n", "'views' appears twice"},
      // Past int: the conversion was undefined (found by tests/fuzz/calibration_file_fuzz).
      {replace("views 14", "views 6e22"), "views = 6e+22 is impossible"},
      {replace("image_size 1280", "image_size 1e300"), "image width = 1e+300 px is impossible"},
      {good.substr(0, good.size() / 2), "is corrupt"},  // cut mid-line or before an entry
  };
  expect_refusals(cases);
}

// A binary file behind a valid first line: the message shows a short escaped
// excerpt of the entry, never its raw bytes.
TEST(CalibrationFile, BinaryBytesAreEscapedInTheMessage) {
  std::string text = "stridecam-calibration 1\n\x89PNG\x01\x02\\";
  for (int i = 0; i < 100; ++i)
    text += static_cast<char>(0xA0 + i % 32);
  auto r = parse_calibration(text + "\n", "cam.txt");
  ASSERT_FALSE(r.is_ok());
  const std::string message(r.status().message());
  EXPECT_EQ(
      message,
      "calibration file 'cam.txt' is corrupt: unknown entry "
      "'\\x89PNG\\x01\\x02\\x5C\\xA0\\xA1\\xA2\\xA3\\xA4\\xA5\\xA6\\xA7\\xA8\\xA9\\xAA\\xAB\\xAC"
      "\\xAD\\xAE\\xAF\\xB0...'");
  for (char c : message)
    EXPECT_TRUE(c >= 0x20 && c < 0x7F) << static_cast<int>(static_cast<unsigned char>(c));
}

// The files: each refused in one sentence naming the value.
TEST(CalibrationFile, ImpossibleValuesAreRefusedByName) {
  const std::string good = format_calibration(example());
  auto replace = [&](const std::string& from, const std::string& to) {
    return replaced(good, from, to);
  };
  const std::pair<std::string, std::string> cases[] = {
      {replace("distortion -0.21", "distortion 1e30"), "k1 = 1e+30 is impossible (-1000 to 1000)"},
      {replace("camera_matrix 1001.5 1000.25", "camera_matrix 1e-9 1e-9"),
       "fx = 1e-09 px is impossible (25.6 to 128000 px)"},
      {replace("board 9 6 25\n", "board 9 6 -25\n"),
       "square size = -25 mm is impossible (above 0 and at most 1000 mm)"},
      {replace("image_size 1280 720", "image_size 1e30 720"),
       "image width = 1e+30 px is impossible (a whole number from 1 to 16384 px)"},
      {replace("views 14", "views 2.5"), "views = 2.5 is impossible (a whole number from 1 to"},
      {replace("1e-04 -2e-04", "5 -2e-04"), "p1 = 5 is impossible (-1 to 1)"},
  };
  expect_refusals(cases);
}

// The fit the issue reported (fx 3508, k2 39.7 on a 640-wide image) is
// possible but implausible; the example camera is plausible.
TEST(CalibrationFile, AnImplausibleFitIsNamed) {
  EXPECT_EQ(implausible_calibration_fit(example()), "");
  CameraCalibration c = example();
  c.width_px = 640, c.height_px = 480;
  c.fx = 3508, c.fy = 3500, c.cx = 320, c.cy = 240;
  c.k2 = 39.7;
  EXPECT_EQ(impossible_calibration_value(c), "");
  EXPECT_EQ(implausible_calibration_fit(c),
            "fx 3508 px on a 640 px wide image is a 10-degree field of view (a camera beside a "
            "treadmill sees 20 to 150 degrees), k2 39.7 is beyond +-10");
}

TEST(CalibrationFile, SavesAtomicallyAndLoads) {
  const std::string dir = testing::fresh_test_dir("calibration_file");
  ASSERT_TRUE(save_calibration(example(), dir + "/cam.txt").is_ok());
  auto loaded = load_calibration(dir + "/cam.txt");
  ASSERT_TRUE(loaded.is_ok());
  EXPECT_DOUBLE_EQ(loaded->cy, 359.8);
  auto missing = load_calibration(dir + "/nope.txt");
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.status().message().find("does not exist"), std::string::npos);
  EXPECT_FALSE(save_calibration(example(), dir + "/no/such/dir/cam.txt").is_ok());
}

TEST(CalibrationFile, UndistortInvertsTheLensModel) {
  const CameraCalibration c = example();
  for (double x : {10.0, 300.0, 640.0, 1200.0}) {
    for (double y : {15.0, 360.0, 700.0}) {
      double dx = 0, dy = 0, ux = 0, uy = 0;
      distort_pixel(c, x, y, &dx, &dy);
      undistort_pixel(c, dx, dy, &ux, &uy);
      EXPECT_NEAR(ux, x, 0.01) << x << "," << y;
      EXPECT_NEAR(uy, y, 0.01);
    }
  }
  double dx = 0, dy = 0;
  distort_pixel(c, 1200, 700, &dx, &dy);
  EXPECT_GT(std::hypot(dx - 1200, dy - 700), 20);  // barrel distortion pulls corners in
}

}  // namespace
}  // namespace stridecam
