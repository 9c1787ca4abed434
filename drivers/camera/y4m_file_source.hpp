// Reads YUV4MPEG2 (.y4m) files without FFmpeg: the uncompressed format of the
// synthetic generator, usable on the board (whose OpenCV has no videoio) and
// under valgrind. 8-bit 4:2:0 streams (luma and chroma planes) and mono ones (luma only).
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "drivers/camera/frame_source.hpp"

namespace stridecam {

class Y4mFileSource final : public FrameSource {
 public:
  // fps_override > 0 replaces the header's rate, so a file whose F field is
  // missing or broken still opens when the user gives the rate.
  static Result<std::unique_ptr<Y4mFileSource>> open(const std::string& path,
                                                     double fps_override = 0.0);
  // Reads an already open stream (a file, a pipe, fmemopen'd bytes for the
  // fuzzer), which it closes; `name` stands for it in messages.
  static Result<std::unique_ptr<Y4mFileSource>> open_stream(std::FILE* file, std::string name,
                                                            double fps_override = 0.0);
  ~Y4mFileSource() override;

  const VideoInfo& info() const override { return info_; }
  Status next(Frame& frame) override;

 private:
  Y4mFileSource() = default;
  Status parse_header(double fps_override);

  std::string path_;
  std::FILE* file_ = nullptr;
  VideoInfo info_;
  std::size_t chroma_bytes_ = 0;
  std::vector<std::uint8_t> luma_;
  std::vector<std::uint8_t> chroma_;  // the Cb plane, then the Cr plane (4:2:0), as in the file
  std::uint64_t sequence_ = 0;
};

}  // namespace stridecam
