#include "drivers/camera/y4m_file_source.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <utility>

namespace stridecam {
namespace {

constexpr std::string_view kMagic = "YUV4MPEG2";
constexpr std::size_t kMaxHeaderBytes = 1024;

bool read_line(std::FILE* f, char* buf, std::size_t cap, std::size_t& len) {
  len = 0;
  for (;;) {
    const int c = std::fgetc(f);
    if (c == EOF) return false;
    if (c == '\n') break;
    if (len + 1 >= cap) return false;
    buf[len++] = static_cast<char>(c);
  }
  buf[len] = '\0';
  return true;
}

}  // namespace

Result<std::unique_ptr<Y4mFileSource>> Y4mFileSource::open(const std::string& path,
                                                           double fps_override) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    return Status::error(StatusCode::kNotFound, "cannot open '%s': %s", path.c_str(),
                         std::strerror(errno));
  }
  return open_stream(file, path, fps_override);
}

Result<std::unique_ptr<Y4mFileSource>> Y4mFileSource::open_stream(std::FILE* file, std::string name,
                                                                  double fps_override) {
  std::unique_ptr<Y4mFileSource> source(new Y4mFileSource());
  source->path_ = std::move(name);
  source->file_ = file;
  STRIDECAM_RETURN_IF_ERROR(source->parse_header(fps_override));
  return source;
}

Y4mFileSource::~Y4mFileSource() {
  if (file_ != nullptr) std::fclose(file_);
}

Status Y4mFileSource::parse_header(double fps_override) {
  char line[kMaxHeaderBytes];
  std::size_t len = 0;
  if (!read_line(file_, line, sizeof line, len) ||
      std::string_view(line, len).substr(0, kMagic.size()) != kMagic) {
    return Status::error(StatusCode::kDataLoss, "'%s' is not a YUV4MPEG2 video", path_.c_str());
  }
  long fps_num = 0, fps_den = 1;
  std::string_view colour = "420jpeg";
  char* save = nullptr;
  for (char* tok = strtok_r(line + kMagic.size(), " ", &save); tok;
       tok = strtok_r(nullptr, " ", &save)) {
    const char* value = tok + 1;
    switch (tok[0]) {
      case 'W':
        info_.width = std::atoi(value);
        break;
      case 'H':
        info_.height = std::atoi(value);
        break;
      case 'F':
        std::sscanf(value, "%ld:%ld", &fps_num, &fps_den);
        break;
      case 'C':
        colour = value;
        break;
      default:
        break;  // interlacing, aspect, comments: not needed
    }
  }
  if (info_.width <= 0 || info_.height <= 0 || info_.width > 8192 || info_.height > 8192) {
    return Status::error(StatusCode::kDataLoss, "'%s' has an invalid frame size", path_.c_str());
  }
  if (fps_override > 0) {
    info_.fps = fps_override;
  } else if (fps_num <= 0 || fps_den <= 0) {
    return Status::error(StatusCode::kDataLoss,
                         "'%s' has an invalid frame rate (F%ld:%ld): give it with --fps",
                         path_.c_str(), fps_num, fps_den);
  } else {
    info_.fps = static_cast<double>(fps_num) / static_cast<double>(fps_den);
  }
  // 0.001 fps at least, so frame timestamps (ns, 64 bits) cannot overflow.
  if (!(info_.fps >= 1e-3 && info_.fps <= 1e6)) {
    return Status::error(StatusCode::kDataLoss, "'%s' has an invalid frame rate", path_.c_str());
  }
  const std::size_t luma =
      static_cast<std::size_t>(info_.width) * static_cast<std::size_t>(info_.height);
  const std::size_t cw = static_cast<std::size_t>((info_.width + 1) / 2);
  const std::size_t ch = static_cast<std::size_t>((info_.height + 1) / 2);
  if (colour.substr(0, 3) == "420") {
    chroma_bytes_ = 2 * cw * ch;
  } else if (colour == "mono") {
    chroma_bytes_ = 0;
  } else {
    return Status::error(StatusCode::kInvalidArgument,
                         "'%s' uses colour space C%.*s; only 8-bit 4:2:0 and mono are supported",
                         path_.c_str(), static_cast<int>(colour.size()), colour.data());
  }
  luma_.resize(luma);
  chroma_.resize(chroma_bytes_);

  // Frame count from the file size when every frame header is a bare "FRAME".
  const long data_start = std::ftell(file_);
  if (data_start >= 0 && std::fseek(file_, 0, SEEK_END) == 0) {
    const long end = std::ftell(file_);
    const std::size_t per_frame = 6 + luma + chroma_bytes_;
    if (end >= data_start)
      info_.frame_count =
          static_cast<std::int64_t>(static_cast<std::size_t>(end - data_start) / per_frame);
    std::fseek(file_, data_start, SEEK_SET);
  }
  return Status::ok();
}

Status Y4mFileSource::next(Frame& frame) {
  char line[kMaxHeaderBytes];
  std::size_t len = 0;
  if (!read_line(file_, line, sizeof line, len)) {
    if (len == 0 && std::feof(file_))
      return Status::error(StatusCode::kEndOfStream, "end of video");
    return Status::error(StatusCode::kDataLoss, "'%s' is truncated or corrupt at frame %llu",
                         path_.c_str(), static_cast<unsigned long long>(sequence_));
  }
  if (std::string_view(line, len).substr(0, 5) != "FRAME") {
    return Status::error(StatusCode::kDataLoss, "'%s' is corrupt at frame %llu (no FRAME marker)",
                         path_.c_str(), static_cast<unsigned long long>(sequence_));
  }
  if (std::fread(luma_.data(), 1, luma_.size(), file_) != luma_.size() ||
      std::fread(chroma_.data(), 1, chroma_.size(), file_) != chroma_.size()) {
    return Status::error(StatusCode::kDataLoss, "'%s' is truncated at frame %llu", path_.c_str(),
                         static_cast<unsigned long long>(sequence_));
  }
  frame.luma = {luma_.data(), info_.width, info_.height, info_.width};
  frame.u = frame.v = {};
  if (chroma_bytes_ > 0) {
    const int cw = (info_.width + 1) / 2, ch = (info_.height + 1) / 2;
    frame.u = {chroma_.data(), cw, ch, cw};
    frame.v = {chroma_.data() + static_cast<std::ptrdiff_t>(cw) * ch, cw, ch, cw};
  }
  frame.timestamp_ns = static_cast<std::int64_t>(static_cast<double>(sequence_) * 1e9 / info_.fps);
  frame.sequence = sequence_++;
  return Status::ok();
}

}  // namespace stridecam
