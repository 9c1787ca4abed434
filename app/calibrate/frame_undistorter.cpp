#include "app/calibrate/frame_undistorter.hpp"

#include <opencv2/imgproc.hpp>

#include "algo/core/check.hpp"

namespace stridecam {

Status FrameUndistorter::configure(const CameraCalibration& c, int width_px, int height_px) {
  if (width_px != c.width_px || height_px != c.height_px) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the calibration is for %dx%d images but the video is %dx%d", c.width_px,
                         c.height_px, width_px, height_px);
  }
  // Each undistorted pixel looks up where the lens put it: the forward model,
  // as cv::initUndistortRectifyMap (calib3d, absent on the board) computes it.
  map_x_.create(height_px, width_px, CV_32FC1);
  map_y_.create(height_px, width_px, CV_32FC1);
  for (int v = 0; v < height_px; ++v) {
    for (int u = 0; u < width_px; ++u) {
      double xd = 0, yd = 0;
      distort_pixel(c, u, v, &xd, &yd);
      map_x_.at<float>(v, u) = static_cast<float>(xd);
      map_y_.at<float>(v, u) = static_cast<float>(yd);
    }
  }
  return Status::ok();
}

void FrameUndistorter::apply(ConstGrayView in, GrayView out) const {
  STRIDECAM_CHECK(!map_x_.empty() && in.same_size(out.width, out.height) &&
                  in.same_size(map_x_.cols, map_x_.rows));
  const cv::Mat src(in.height, in.width, CV_8UC1, const_cast<std::uint8_t*>(in.data),
                    static_cast<std::size_t>(in.stride));
  cv::Mat dst(out.height, out.width, CV_8UC1, out.data, static_cast<std::size_t>(out.stride));
  cv::remap(src, dst, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace stridecam
