// The --background image (an empty treadmill) as a frame for the segmenter
// (host builds: it needs OpenCV imgcodecs). Its luma is read as it always was
// (IMREAD_GRAYSCALE); a colour picture adds its Cb/Cr through BgrChroma, the
// video reader's conversion, and a grey one stays luma-only.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "drivers/camera/bgr_chroma.hpp"

namespace stridecam {

class BackgroundImage {
 public:
  // kDataLoss when `path` cannot be read as an image.
  Status read(const std::string& path);
  // Valid while this object lives, until the next read().
  ConstYuvView frame() const;

 private:
  cv::Mat gray_;
  bool has_chroma_ = false;
  BgrChroma chroma_;
};

}  // namespace stridecam
