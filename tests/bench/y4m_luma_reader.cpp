#include "tests/bench/y4m_luma_reader.hpp"

#include <cstring>

namespace stridecam::bench {

Y4mLumaReader::~Y4mLumaReader() {
  if (file_) std::fclose(file_);
}

Status Y4mLumaReader::open(const std::string& path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) return Status::error(StatusCode::kNotFound, "cannot open '%s'", path.c_str());
  char header[256] = {};
  if (!std::fgets(header, sizeof header, file_) || std::strncmp(header, "YUV4MPEG2 ", 10) != 0) {
    return Status::error(StatusCode::kDataLoss, "'%s' is not a YUV4MPEG2 video", path.c_str());
  }
  bool mono = false;
  for (char* token = std::strtok(header + 10, " \n"); token; token = std::strtok(nullptr, " \n")) {
    if (token[0] == 'W') width_ = std::atoi(token + 1);
    if (token[0] == 'H') height_ = std::atoi(token + 1);
    if (token[0] == 'C') mono = std::strncmp(token + 1, "mono", 4) == 0;
    if (token[0] == 'F') {
      int num = 0, den = 1;
      if (std::sscanf(token + 1, "%d:%d", &num, &den) == 2 && den > 0) fps_ = double(num) / den;
    }
  }
  if (width_ <= 0 || height_ <= 0 || width_ > 8192 || height_ > 8192) {
    return Status::error(StatusCode::kDataLoss, "'%s' has no valid frame size", path.c_str());
  }
  luma_.resize(static_cast<std::size_t>(width_) * height_);
  chroma_bytes_ = mono ? 0 : 2 * static_cast<std::size_t>((width_ + 1) / 2) * ((height_ + 1) / 2);
  chroma_.resize(chroma_bytes_);
  return Status::ok();
}

Status Y4mLumaReader::next(ConstGrayView& luma) {
  char line[128];
  if (!file_ || !std::fgets(line, sizeof line, file_)) {
    return Status::error(StatusCode::kEndOfStream, "end of video");
  }
  if (std::strncmp(line, "FRAME", 5) != 0)
    return Status::error(StatusCode::kDataLoss, "bad frame header");
  if (std::fread(luma_.data(), 1, luma_.size(), file_) != luma_.size() ||
      std::fread(chroma_.data(), 1, chroma_bytes_, file_) != chroma_bytes_) {
    return Status::error(StatusCode::kDataLoss, "truncated frame");
  }
  luma = {luma_.data(), width_, height_, width_};
  return Status::ok();
}

}  // namespace stridecam::bench
