#include "tests/synth/y4m_writer.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace stridecam::synth {

Status Y4mWriter::open(const std::filesystem::path& file, int width, int height, double fps,
                       bool mono) {
  STRIDECAM_RETURN_IF_ERROR(close());
  if (width <= 0 || height <= 0 || (!mono && (width % 2 || height % 2)))
    return Status::error(StatusCode::kInvalidArgument, "y4m needs an even frame size, not %dx%d",
                         width, height);
  file_ = std::fopen(file.c_str(), "wb");
  if (!file_) return Status::error(StatusCode::kIoError, "cannot create '%s'", file.c_str());
  path_ = file;
  width_ = width;
  height_ = height;
  mono_ = mono;
  long num = std::lround(fps), den = 1;
  if (std::fabs(fps - static_cast<double>(num)) > 1e-6) num = std::lround(fps * 1000), den = 1000;
  std::fprintf(file_, "YUV4MPEG2 W%d H%d F%ld:%ld Ip A1:1 %s\n", width, height, num, den,
               mono ? "Cmono" : "C420jpeg");
  return Status::ok();
}

Status Y4mWriter::write(const cv::Mat& image) {
  if (!file_) return Status::error(StatusCode::kFailedPrecondition, "y4m writer is not open");
  if (image.cols != width_ || image.rows != height_ || image.type() != (mono_ ? CV_8UC1 : CV_8UC3))
    return Status::error(StatusCode::kInvalidArgument, "frame does not match '%s'", path_.c_str());
  std::fputs("FRAME\n", file_);
  const cv::Mat* planes = &image;
  if (!mono_) {
    cv::cvtColor(image, yuv_, cv::COLOR_BGR2YUV_I420);  // Y, then U, then V planes
    planes = &yuv_;
  }
  for (int r = 0; r < planes->rows; ++r)
    if (std::fwrite(planes->ptr(r), 1, planes->cols * planes->elemSize(), file_) !=
        planes->cols * planes->elemSize())
      return Status::error(StatusCode::kIoError, "cannot write '%s' (disk full?)", path_.c_str());
  return Status::ok();
}

Status Y4mWriter::close() {
  if (!file_) return Status::ok();
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  return ok ? Status::ok()
            : Status::error(StatusCode::kIoError, "cannot finish '%s'", path_.c_str());
}

}  // namespace stridecam::synth
