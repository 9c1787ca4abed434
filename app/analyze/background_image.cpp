#include "app/analyze/background_image.hpp"

#include <opencv2/imgcodecs.hpp>

namespace stridecam {

Status BackgroundImage::read(const std::string& path) {
  has_chroma_ = false;
  try {
    gray_ = cv::imread(path, cv::IMREAD_GRAYSCALE);
    // ANYCOLOR keeps a grey image one channel, where IMREAD_COLOR makes it three.
    const cv::Mat colour = gray_.empty() ? cv::Mat() : cv::imread(path, cv::IMREAD_ANYCOLOR);
    if (colour.channels() >= 3 && colour.size() == gray_.size()) {
      chroma_.convert(colour);
      has_chroma_ = true;
    }
  } catch (const cv::Exception&) {
    gray_.release();
  }
  if (gray_.empty()) {
    return Status::error(StatusCode::kDataLoss, "background image '%s' cannot be read",
                         path.c_str());
  }
  return Status::ok();
}

ConstYuvView BackgroundImage::frame() const {
  const ConstGrayView luma = {gray_.ptr<const std::uint8_t>(0), gray_.cols, gray_.rows,
                              static_cast<std::ptrdiff_t>(gray_.step[0])};
  if (!has_chroma_) return luma;
  return {luma, chroma_.u(), chroma_.v()};
}

}  // namespace stridecam
