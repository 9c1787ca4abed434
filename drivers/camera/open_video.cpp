#include "drivers/camera/open_video.hpp"

#include <sys/stat.h>
#include <cerrno>
#include <cstring>

#include "drivers/camera/y4m_file_source.hpp"
#if defined(STRIDECAM_OFFLINE_TOOLS)
#include "drivers/camera/opencv_video_source.hpp"
#endif

namespace stridecam {
namespace {

enum class Sniffed { kY4m, kText, kImage, kOther };

// FFmpeg opens almost anything (text files as "tty" video, a PNG as one
// frame): reject what is plainly not a video before it gets the chance.
Sniffed sniff(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return Sniffed::kOther;
  unsigned char head[4096];
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  auto starts = [&](const char* magic, std::size_t len) {
    return n >= len && std::memcmp(head, magic, len) == 0;
  };
  if (starts("YUV4MPEG2", 9)) return Sniffed::kY4m;
  if (starts("\x89PNG", 4) || starts("\xFF\xD8\xFF", 3) || starts("GIF8", 4) || starts("BM", 2) ||
      starts("II*\0", 4) || starts("MM\0*", 4)) {
    return Sniffed::kImage;
  }
  bool text = n > 0;
  for (std::size_t i = 0; i < n && text; ++i) {
    text = (head[i] >= 0x20 && head[i] < 0x7F) || head[i] == '\n' || head[i] == '\r' ||
           head[i] == '\t';
  }
  return text ? Sniffed::kText : Sniffed::kOther;
}

}  // namespace

Result<std::unique_ptr<FrameSource>> open_video(const std::string& path, double fps_override) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return Status::error(StatusCode::kNotFound, "video '%s' does not exist", path.c_str());
  }
  if (S_ISDIR(st.st_mode)) {
    return Status::error(StatusCode::kInvalidArgument, "'%s' is a directory, not a video",
                         path.c_str());
  }
  if (st.st_size == 0) {
    return Status::error(StatusCode::kDataLoss, "video '%s' is empty", path.c_str());
  }
  const Sniffed kind = sniff(path);
  if (kind == Sniffed::kText) {
    return Status::error(StatusCode::kInvalidArgument, "'%s' is a text file, not a video",
                         path.c_str());
  }
  if (kind == Sniffed::kImage) {
    return Status::error(StatusCode::kInvalidArgument, "'%s' is a still image, not a video",
                         path.c_str());
  }
  if (kind == Sniffed::kY4m) {
    auto y4m = Y4mFileSource::open(path, fps_override);
    if (!y4m) return y4m.status();
    return std::unique_ptr<FrameSource>(std::move(y4m.value()));
  }
#if defined(STRIDECAM_OFFLINE_TOOLS)
  auto video = OpenCvVideoSource::open(path, fps_override);
  if (!video) return video.status();
  return std::unique_ptr<FrameSource>(std::move(video.value()));
#else
  return Status::error(StatusCode::kInvalidArgument,
                       "'%s' is not a .y4m video; this build reads other formats only with "
                       "STRIDECAM_OFFLINE_TOOLS (host builds)",
                       path.c_str());
#endif
}

}  // namespace stridecam
