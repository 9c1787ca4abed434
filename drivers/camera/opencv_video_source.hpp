// Reads any video FFmpeg reads (mp4/mov/avi/...) through OpenCV videoio. Host
// only: Debian's arm64 OpenCV cannot be co-installed with videoio. OpenCV's
// exceptions are caught here and come back as a Status. The luma is
// COLOR_BGR2GRAY, the chroma COLOR_BGR2YUV_I420's Cb and Cr (BgrChroma).
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "drivers/camera/bgr_chroma.hpp"
#include "drivers/camera/frame_source.hpp"

namespace stridecam {

class OpenCvVideoSource final : public FrameSource {
 public:
  // fps_override > 0 replaces the container's frame rate (slow-motion files).
  static Result<std::unique_ptr<OpenCvVideoSource>> open(const std::string& path,
                                                         double fps_override);

  const VideoInfo& info() const override { return info_; }
  Status next(Frame& frame) override;

 private:
  OpenCvVideoSource() = default;

  std::string path_;
  cv::VideoCapture capture_;
  cv::Mat bgr_;
  cv::Mat gray_;
  BgrChroma chroma_;
  VideoInfo info_;
  std::uint64_t sequence_ = 0;
};

}  // namespace stridecam
