// YUV4MPEG2 writer (the uncompressed option): colour as C420jpeg (BT.601
// limited range, as cv::cvtColor's I420 and FFmpeg expect), masks as Cmono.
#pragma once

#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>

#include "algo/core/status.hpp"

namespace stridecam::synth {

class Y4mWriter {
 public:
  Y4mWriter() = default;
  Y4mWriter(const Y4mWriter&) = delete;
  Y4mWriter& operator=(const Y4mWriter&) = delete;
  ~Y4mWriter() { close().is_ok(); }

  // mono: Y plane only (masks). fps is written as a rational (F120:1, F30000:1001).
  Status open(const std::filesystem::path& file, int width, int height, double fps, bool mono);
  Status write(const cv::Mat& image);  // BGR (colour) or 8-bit grey (mono)
  Status close();

 private:
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  int width_ = 0, height_ = 0;
  bool mono_ = false;
  cv::Mat yuv_;
};

}  // namespace stridecam::synth
