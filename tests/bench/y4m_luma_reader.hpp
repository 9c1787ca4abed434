// A tiny YUV4MPEG2 reader for the callgrind binary, which must not link the
// camera drivers (their OpenCV videoio pulls in libraries valgrind 3.19
// cannot run). Keeps the Y plane of 4:2:0 or mono streams.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"

namespace stridecam::bench {

class Y4mLumaReader {
 public:
  Y4mLumaReader() = default;
  Y4mLumaReader(const Y4mLumaReader&) = delete;
  Y4mLumaReader& operator=(const Y4mLumaReader&) = delete;
  ~Y4mLumaReader();

  Status open(const std::string& path);
  // kEndOfStream after the last frame.
  Status next(ConstGrayView& luma);
  int width() const { return width_; }
  int height() const { return height_; }
  double fps() const { return fps_; }

 private:
  std::FILE* file_ = nullptr;
  int width_ = 0, height_ = 0;
  double fps_ = 0.0;
  std::size_t chroma_bytes_ = 0;
  std::vector<std::uint8_t> luma_, chroma_;
};

}  // namespace stridecam::bench
