#include "drivers/camera/bgr_chroma.hpp"

#include <opencv2/imgproc.hpp>

namespace stridecam {

void BgrChroma::convert(const cv::Mat& bgr) {
  const int pad_right = bgr.cols % 2, pad_bottom = bgr.rows % 2;
  const cv::Mat* even = &bgr;
  if (pad_right != 0 || pad_bottom != 0) {
    cv::copyMakeBorder(bgr, padded_, 0, pad_bottom, 0, pad_right, cv::BORDER_REPLICATE);
    even = &padded_;
  }
  cv::cvtColor(*even, i420_, cv::COLOR_BGR2YUV_I420);
  width_ = even->cols;
  height_ = even->rows;
}

ConstGrayView BgrChroma::plane(int index) const {
  if (i420_.empty()) return {};
  const int cw = width_ / 2, ch = height_ / 2;
  const std::uint8_t* y = i420_.ptr<const std::uint8_t>(0);
  const std::ptrdiff_t luma_bytes = static_cast<std::ptrdiff_t>(width_) * height_;
  const std::ptrdiff_t chroma_bytes = static_cast<std::ptrdiff_t>(cw) * ch;
  return {y + luma_bytes + index * chroma_bytes, cw, ch, cw};
}

}  // namespace stridecam
