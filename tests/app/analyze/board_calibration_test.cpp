// Zhang calibration on checkerboard photos rendered with a known camera
// (cv::projectPoints with distortion), and `stridecam calibrate` as a user
// runs it.
#include "app/calibrate/board_calibration.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>

#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

const cv::Matx33d kCamera(600, 0, 320, 0, 600, 240, 0, 0, 1);
const cv::Vec<double, 5> kDistortion(-0.15, 0.05, 0, 0, 0);
constexpr int kCols = 9, kRows = 6;  // inner corners
constexpr double kSquareM = 0.03;

// The board (10 x 7 squares and a white margin) seen from pose (rvec, tvec)
// through `camera`.
cv::Mat render_board(const cv::Vec3d& rvec, const cv::Vec3d& tvec,
                     const cv::Matx33d& camera = kCamera) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(90));
  auto project = [&](const std::vector<cv::Point3d>& pts) {
    std::vector<cv::Point2d> out;
    cv::projectPoints(pts, rvec, tvec, camera, kDistortion, out);
    std::vector<cv::Point> px;
    for (const auto& p : out)
      px.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));  // 4 fractional bits
    return px;
  };
  // A square's outline, each edge sampled so distortion bends it as a lens does.
  auto outline = [&](double x0, double y0, double x1, double y1) {
    std::vector<cv::Point3d> pts;
    const int n = 8;
    for (int i = 0; i < n; ++i)
      pts.emplace_back(x0 + (x1 - x0) * i / n, y0, 0);
    for (int i = 0; i < n; ++i)
      pts.emplace_back(x1, y0 + (y1 - y0) * i / n, 0);
    for (int i = 0; i < n; ++i)
      pts.emplace_back(x1 - (x1 - x0) * i / n, y1, 0);
    for (int i = 0; i < n; ++i)
      pts.emplace_back(x0, y1 - (y1 - y0) * i / n, 0);
    return project(pts);
  };
  const double s = kSquareM;
  // Squares -1..kCols-1 by -1..kRows-1: the inner corners are at 0..kCols-1.
  std::vector<std::vector<cv::Point>> white = {
      outline(-2 * s, -2 * s, (kCols + 1) * s, (kRows + 1) * s)};
  cv::fillPoly(img, white, cv::Scalar(235), cv::LINE_AA, 4);
  for (int r = -1; r < kRows; ++r)
    for (int c = -1; c < kCols; ++c)
      if ((r + c + 2) % 2 == 0) {
        std::vector<std::vector<cv::Point>> sq = {outline(c * s, r * s, (c + 1) * s, (r + 1) * s)};
        cv::fillPoly(img, sq, cv::Scalar(25), cv::LINE_AA, 4);
      }
  cv::GaussianBlur(img, img, {3, 3}, 0.7);
  cv::Mat noise(img.size(), CV_8SC1);
  cv::randn(noise, 0, 2);
  cv::add(img, noise, img, cv::noArray(), CV_8UC1);
  return img;
}

// Eight views around the board, and one fronto-parallel at 0.8 m (the plane).
// A camera `zoom` times longer sees them from `zoom` times as far.
std::vector<std::string> write_views(const std::string& dir, int count, double zoom = 1) {
  const cv::Vec3d poses[][2] = {
      {{0.3, -0.3, 0.05}, {-0.12, -0.08, 0.55}}, {{-0.3, 0.35, -0.05}, {-0.15, -0.06, 0.6}},
      {{0.45, 0.1, 0.1}, {-0.14, -0.1, 0.65}},   {{-0.1, -0.5, 0.0}, {-0.1, -0.07, 0.6}},
      {{0.2, 0.45, 0.2}, {-0.16, -0.05, 0.58}},  {{-0.4, -0.2, -0.15}, {-0.12, -0.09, 0.62}},
      {{0.05, 0.3, 0.3}, {-0.11, -0.11, 0.56}},  {{0.35, -0.1, -0.25}, {-0.13, -0.06, 0.7}},
  };
  std::vector<std::string> paths;
  for (int i = 0; i < count; ++i) {
    const std::string p = dir + "/view" + std::to_string(i) + ".png";
    const cv::Matx33d camera(kCamera(0, 0) * zoom, 0, kCamera(0, 2), 0, kCamera(1, 1) * zoom,
                             kCamera(1, 2), 0, 0, 1);
    const cv::Vec3d t = poses[i][1];
    cv::imwrite(p, render_board(poses[i][0], {t[0], t[1], t[2] * zoom}, camera));
    paths.push_back(p);
  }
  return paths;
}

std::string write_plane(const std::string& dir) {
  const std::string p = dir + "/plane.png";
  cv::imwrite(p, render_board({0, 0, 0}, {-0.135, -0.075, 0.8}));
  return p;
}

TEST(BoardCalibration, RecoversTheRenderingCameraAndThePlaneScale) {
  const std::string dir = testing::fresh_test_dir("board_calibration_ok");
  const auto views = write_views(dir, 8);
  auto run = calibrate_from_images(views, {kCols, kRows, 30}, write_plane(dir));
  ASSERT_TRUE(run.is_ok()) << run.status().message();
  const CameraCalibration& c = run->calibration;
  EXPECT_EQ(c.views, 8);
  EXPECT_TRUE(run->unusable.empty());
  EXPECT_NEAR(c.fx, 600, 6);
  EXPECT_NEAR(c.fy, 600, 6);
  EXPECT_NEAR(c.cx, 320, 5);
  EXPECT_NEAR(c.cy, 240, 5);
  EXPECT_NEAR(c.k1, -0.15, 0.03);
  EXPECT_LT(c.reprojection_error_px, 0.5);
  ASSERT_TRUE(c.plane_px_per_m.has_value());
  EXPECT_NEAR(*c.plane_px_per_m, 600 / 0.8, 750 * 0.01);  // f / Z
}

TEST(BoardCalibration, TooFewViewsSayHowManyAreNeeded) {
  const std::string dir = testing::fresh_test_dir("board_calibration_few");
  auto run = calibrate_from_images(write_views(dir, 2), {kCols, kRows, 30}, "");
  ASSERT_FALSE(run.is_ok());
  EXPECT_NE(run.status().message().find("only 2 of 2 images show the 9x6-corner board, at least 3"),
            std::string::npos)
      << run.status().message();
}

TEST(BoardCalibration, UnusableImagesAreNamedAndSkipped) {
  const std::string dir = testing::fresh_test_dir("board_calibration_unusable");
  auto views = write_views(dir, 5);
  cv::imwrite(dir + "/blank.png", cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  std::ofstream(dir + "/notes.png") << "not an image";
  views.push_back(dir + "/blank.png");
  views.push_back(dir + "/notes.png");
  auto run = calibrate_from_images(views, {kCols, kRows, 30}, "");
  ASSERT_TRUE(run.is_ok()) << run.status().message();
  EXPECT_EQ(run->calibration.views, 5);
  ASSERT_EQ(run->unusable.size(), 2U);
  EXPECT_EQ(run->unusable[0], "blank.png (no board found)");
  EXPECT_EQ(run->unusable[1], "notes.png (not an image)");

  const std::vector<std::string> mostly_bad = {views[0], views[1], dir + "/blank.png",
                                               dir + "/notes.png"};
  auto bad = calibrate_from_images(mostly_bad, {kCols, kRows, 30}, "");
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("unusable: blank.png (no board found), notes.png"),
            std::string::npos)
      << bad.status().message();
  // The wrong corner count finds no board anywhere.
  const std::vector<std::string> three = {views[0], views[1], views[2]};
  auto wrong = calibrate_from_images(three, {8, 6, 30}, "");
  ASSERT_FALSE(wrong.is_ok());
  EXPECT_NE(wrong.status().message().find("only 0 of 3"), std::string::npos);
}

TEST(CalibrateCommand, WritesTheFileOrSaysWhyNot) {
  const auto help = testing::run_command({STRIDECAM_BINARY, "--help"});
  if (help.out.find("  calibrate ") == std::string::npos)
    GTEST_SKIP() << "'calibrate' is not in the command table yet";
  const std::string dir = testing::fresh_test_dir("calibrate_command");
  const auto views = write_views(dir, 6);
  std::vector<std::string> argv = {STRIDECAM_BINARY, "calibrate"};
  argv.insert(argv.end(), views.begin(), views.end());
  std::vector<std::string> ok = argv;
  ok.insert(ok.end(), {"--square", "30", "--plane", write_plane(dir), "--out", dir + "/cam.txt"});
  const auto r = testing::run_command(ok);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("from 6 views"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("running plane"), std::string::npos) << r.out;
  auto loaded = load_calibration(dir + "/cam.txt");
  ASSERT_TRUE(loaded.is_ok()) << loaded.status().message();
  EXPECT_NEAR(loaded->fx, 600, 8);

  const auto few = testing::run_command(
      {STRIDECAM_BINARY, "calibrate", views[0], "--square", "30", "--out", dir + "/few.txt"});
  EXPECT_EQ(few.exit_code, 1);
  EXPECT_EQ(std::count(few.err.begin(), few.err.end(), '\n'), 1) << few.err;
  EXPECT_NE(few.err.find("at least 3"), std::string::npos) << few.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/few.txt"));

  const auto usage = testing::run_command({STRIDECAM_BINARY, "calibrate", views[0], "--out", "x"});
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_NE(usage.err.find("--square"), std::string::npos);
  const auto board = testing::run_command(
      {STRIDECAM_BINARY, "calibrate", views[0], "--square", "30", "--board", "9by6", "--out", "x"});
  EXPECT_EQ(board.exit_code, 2);
  EXPECT_NE(board.err.find("COLSxROWS"), std::string::npos);
}

// Damaged and missing photos reach the user as the tool's own lines only:
// no "libpng error" from the PNG decoder, no "[ WARN ]" from OpenCV's log.
TEST(CalibrateCommand, LibraryMessagesStayOffStderr) {
  const std::string dir = testing::fresh_test_dir("calibrate_command_quiet");
  auto views = write_views(dir, 5);
  const std::string png = testing::read_file(views[0]);
  std::ofstream(dir + "/cut.png", std::ios::binary) << png.substr(0, png.size() / 3);
  std::ofstream(dir + "/notes.png") << "not an image";
  std::vector<std::string> argv = {STRIDECAM_BINARY, "calibrate"};
  argv.insert(argv.end(), views.begin(), views.end());
  argv.insert(argv.end(),
              {dir + "/cut.png", dir + "/notes.png", "--square", "30", "--out", dir + "/cam.txt"});
  const auto r = testing::run_command(argv);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("skipped cut.png (not an image)"), std::string::npos) << r.out;
  const auto missing =
      testing::run_command({STRIDECAM_BINARY, "calibrate", views[0], dir + "/missing.png",
                            "--square", "30", "--out", dir + "/cam2.txt"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "stridecam calibrate: image '" + dir + "/missing.png' does not exist\n");
}

// A long lens (a 13-degree field of view) fits well but is not a camera
// beside a treadmill: the file is written, and a warning says why it is
// suspect.
TEST(CalibrateCommand, WarnsAboutAnImplausibleFit) {
  const std::string dir = testing::fresh_test_dir("calibrate_command_implausible");
  const auto views = write_views(dir, 8, 4.5);
  std::vector<std::string> argv = {STRIDECAM_BINARY, "calibrate"};
  argv.insert(argv.end(), views.begin(), views.end());
  argv.insert(argv.end(), {"--square", "30", "--out", dir + "/cam.txt"});
  const auto r = testing::run_command(argv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("stridecam calibrate: warning: the fit is implausible: fx ", 0), 0U)
      << r.err;
  EXPECT_NE(r.err.find("px on a 640 px wide image is a "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-degree field of view (a camera beside a treadmill sees 20 to 150 "
                       "degrees)"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/cam.txt"));
}

}  // namespace
}  // namespace stridecam
