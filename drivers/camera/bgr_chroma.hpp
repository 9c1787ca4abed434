// The Cb and Cr planes of a BGR picture in 4:2:0, through OpenCV's
// COLOR_BGR2YUV_I420 (BT.601), for the video reader and the --background
// image. Only the chroma is taken: that conversion's Y plane is studio range
// (16-235) and differs from COLOR_BGR2GRAY, which stays the luma everywhere
// (analyze's luma-driven results do not change). Odd sizes are padded by one
// replicated column/row, so the planes are (width + 1) / 2 x (height + 1) / 2
// as the segmenter expects. Buffers are reused while the size stays the same.
#pragma once

#include <opencv2/core.hpp>

#include "algo/core/image_view.hpp"

namespace stridecam {

class BgrChroma {
 public:
  // `bgr`: 8-bit, 3 channels. Throws cv::Exception as OpenCV does: callers
  // are at the driver edge and turn it into a Status.
  void convert(const cv::Mat& bgr);
  // Valid until the next convert().
  ConstGrayView u() const { return plane(0); }
  ConstGrayView v() const { return plane(1); }

 private:
  ConstGrayView plane(int index) const;

  cv::Mat padded_;  // bgr with an even size, when it has not
  cv::Mat i420_;    // Y, then U, then V, each contiguous
  int width_ = 0;   // the (even) size converted
  int height_ = 0;
};

}  // namespace stridecam
