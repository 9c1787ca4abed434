#include "app/calibrate/board_calibration.hpp"

#include <png.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace stridecam {
namespace {

std::string base_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// OpenCV's own log lines ("[ WARN:0@0.02] ... imread_(...)") stay off the
// terminal while calibrating: every problem reaches the user as a message.
class SilentOpenCvLog {
 public:
  SilentOpenCvLog()
      : previous_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {}
  ~SilentOpenCvLog() { cv::utils::logging::setLogLevel(previous_); }
  SilentOpenCvLog(const SilentOpenCvLog&) = delete;
  SilentOpenCvLog& operator=(const SilentOpenCvLog&) = delete;

 private:
  cv::utils::logging::LogLevel previous_;
};

bool is_png(const std::string& path) {
  char head[8] = {};
  std::ifstream(path, std::ios::binary).read(head, sizeof head);
  return std::memcmp(head, "\x89PNG\r\n\x1a\n", sizeof head) == 0;
}

// A PNG through libpng's simplified API, which returns its errors instead of
// printing "libpng error: ..." as OpenCV's decoder lets it.
cv::Mat read_png_gray(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return {};
  image.format = PNG_FORMAT_GRAY;
  cv::Mat gray(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC1);
  if (!png_image_finish_read(&image, nullptr, gray.data, static_cast<png_int_32>(gray.step[0]),
                             nullptr)) {
    png_image_free(&image);
    return {};
  }
  return gray;
}

// Gray image or empty; OpenCV's exceptions stop here.
cv::Mat read_gray(const std::string& path) {
  if (is_png(path)) return read_png_gray(path);
  try {
    return cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    return {};
  }
}

bool find_corners(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>& corners) {
  const cv::Size pattern(board.cols, board.rows);
  if (!cv::findChessboardCorners(
          gray, pattern, corners,
          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK)) {
    return false;
  }
  cv::cornerSubPix(gray, corners, {5, 5}, {-1, -1},
                   {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.01});
  return true;
}

std::vector<cv::Point3f> board_points_m(const BoardSpec& board) {
  std::vector<cv::Point3f> points;
  const float square_m = static_cast<float>(board.square_mm / 1000.0);
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c)
      points.emplace_back(static_cast<float>(c) * square_m, static_cast<float>(r) * square_m, 0.f);
  return points;
}

// Pixels per metre of the undistorted image at the board's centre: the
// square root of the plane-to-image Jacobian's determinant.
Result<double> plane_scale(const std::string& path, const BoardSpec& board, const cv::Size& size,
                           const cv::Mat& k, const cv::Mat& d) {
  const cv::Mat gray = read_gray(path);
  if (gray.empty()) {
    return Status::error(StatusCode::kDataLoss, "plane image '%s' cannot be read as an image",
                         base_name(path).c_str());
  }
  if (gray.size() != size) {
    return Status::error(StatusCode::kInvalidArgument,
                         "plane image '%s' is %dx%d but the calibration views are %dx%d",
                         base_name(path).c_str(), gray.cols, gray.rows, size.width, size.height);
  }
  std::vector<cv::Point2f> corners, undistorted;
  if (!find_corners(gray, board, corners)) {
    return Status::error(StatusCode::kNotFound, "plane image '%s' shows no %dx%d-corner board",
                         base_name(path).c_str(), board.cols, board.rows);
  }
  cv::undistortPoints(corners, undistorted, k, d, cv::noArray(), k);
  std::vector<cv::Point2f> plane;
  for (const cv::Point3f& p : board_points_m(board))
    plane.emplace_back(p.x, p.y);
  const cv::Mat h = cv::findHomography(plane, undistorted, 0);
  if (h.empty()) {
    return Status::error(StatusCode::kDataLoss, "plane image '%s': the board is degenerate",
                         base_name(path).c_str());
  }
  const double x = plane[plane.size() / 2].x, y = plane[plane.size() / 2].y;
  const double u = h.at<double>(0, 0) * x + h.at<double>(0, 1) * y + h.at<double>(0, 2);
  const double v = h.at<double>(1, 0) * x + h.at<double>(1, 1) * y + h.at<double>(1, 2);
  const double w = h.at<double>(2, 0) * x + h.at<double>(2, 1) * y + h.at<double>(2, 2);
  auto du = [&](int col) {
    return (h.at<double>(0, col) * w - u * h.at<double>(2, col)) / (w * w);
  };
  auto dv = [&](int col) {
    return (h.at<double>(1, col) * w - v * h.at<double>(2, col)) / (w * w);
  };
  return std::sqrt(std::abs(du(0) * dv(1) - du(1) * dv(0)));
}

// The board's corners in every image that shows it, all of one size; the
// others listed in run->unusable.
Status collect_views(std::span<const std::string> images, const BoardSpec& board,
                     CalibrationRun* run, std::vector<std::vector<cv::Point2f>>* image_points,
                     cv::Size* size) {
  for (const std::string& path : images) {
    const cv::Mat gray = read_gray(path);
    if (gray.empty()) {
      if (!std::filesystem::exists(path)) {
        return Status::error(StatusCode::kNotFound, "image '%s' does not exist", path.c_str());
      }
      run->unusable.push_back(base_name(path) + " (not an image)");
      continue;
    }
    if (size->empty()) *size = gray.size();
    if (gray.size() != *size) {
      return Status::error(StatusCode::kInvalidArgument,
                           "image '%s' is %dx%d but the first image is %dx%d: all views must "
                           "come from one camera mode",
                           base_name(path).c_str(), gray.cols, gray.rows, size->width,
                           size->height);
    }
    std::vector<cv::Point2f> corners;
    if (!find_corners(gray, board, corners)) {
      run->unusable.push_back(base_name(path) + " (no board found)");
      continue;
    }
    image_points->push_back(std::move(corners));
  }
  const int usable = static_cast<int>(image_points->size());
  if (usable >= kMinCalibrationViews) return Status::ok();
  std::string which;
  for (const std::string& u : run->unusable)
    which += (which.empty() ? "" : ", ") + u;
  return Status::error(StatusCode::kInvalidArgument,
                       "only %d of %zu images show the %dx%d-corner board, at least %d are "
                       "needed%s%s",
                       usable, images.size(), board.cols, board.rows, kMinCalibrationViews,
                       which.empty() ? "" : "; unusable: ", which.c_str());
}

// Zhang's calibration of the views: the camera matrix k, the distortion d.
Result<double> fit_camera(const std::vector<std::vector<cv::Point2f>>& image_points,
                          const BoardSpec& board, cv::Size size, cv::Mat& k, cv::Mat& d) {
  const std::vector<std::vector<cv::Point3f>> object_points(image_points.size(),
                                                            board_points_m(board));
  std::vector<cv::Mat> rvecs, tvecs;
  // Few views cannot pin down the sixth-order radial term.
  const int flags = image_points.size() < 8 ? cv::CALIB_FIX_K3 : 0;
  double rms = 0;
  try {
    rms = cv::calibrateCamera(object_points, image_points, size, k, d, rvecs, tvecs, flags);
  } catch (const cv::Exception& e) {
    return Status::error(StatusCode::kInvalidArgument, "calibration failed: %s", e.what());
  }
  if (!std::isfinite(rms) || rms > kMaxReprojectionErrorPx) {
    return Status::error(StatusCode::kInvalidArgument,
                         "calibration failed: the views disagree (reprojection error %.2f px, at "
                         "most %.1f px is usable); check the board size and square count",
                         rms, kMaxReprojectionErrorPx);
  }
  return rms;
}

}  // namespace

Result<CalibrationRun> calibrate_from_images(std::span<const std::string> images,
                                             const BoardSpec& board,
                                             const std::string& plane_image) {
  if (board.cols < 3 || board.rows < 3 || !(board.square_mm > 0)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the board needs at least 3x3 inner corners and a positive square size");
  }
  const SilentOpenCvLog quiet;
  CalibrationRun run;
  std::vector<std::vector<cv::Point2f>> image_points;
  cv::Size size;
  STRIDECAM_RETURN_IF_ERROR(collect_views(images, board, &run, &image_points, &size));
  cv::Mat k, d;
  const Result<double> rms = fit_camera(image_points, board, size, k, d);
  if (!rms) return rms.status();
  CameraCalibration& c = run.calibration;
  c.width_px = size.width;
  c.height_px = size.height;
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  const double* dist = d.ptr<double>();
  c.k1 = dist[0], c.k2 = dist[1], c.p1 = dist[2], c.p2 = dist[3],
  c.k3 = d.total() > 4 ? dist[4] : 0;
  c.reprojection_error_px = rms.value();
  c.views = static_cast<int>(image_points.size());
  c.board_cols = board.cols;
  c.board_rows = board.rows;
  c.square_mm = board.square_mm;
  if (!plane_image.empty()) {
    auto scale = plane_scale(plane_image, board, size, k, d);
    if (!scale) return scale.status();
    c.plane_px_per_m = scale.value();
  }
  return run;
}

}  // namespace stridecam
