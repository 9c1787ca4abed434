// Where frames come from: the live camera, a recorded video, or a fake. The
// pipeline sees only this interface. A source owns its frame buffers; a Frame
// borrows them until the next call to next().
#pragma once

#include <cstdint>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"

namespace stridecam {

struct VideoInfo {
  int width = 0;
  int height = 0;
  double fps = 0.0;
  std::int64_t frame_count = -1;  // -1 when the source cannot tell (live camera)
};

struct Frame {
  ConstGrayView luma;             // Y plane (BT.601 luma), full source resolution
  ConstGrayView u, v;             // Cb, Cr at half size (4:2:0); empty for a luma-only source
  std::int64_t timestamp_ns = 0;  // sensor time, or frame / fps for files
  std::uint64_t sequence = 0;     // counts from 0; gaps mean dropped frames

  ConstYuvView yuv() const { return {luma, u, v}; }
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const VideoInfo& info() const = 0;
  // Fills `frame`; kEndOfStream after the last frame; kDataLoss on a corrupt or
  // truncated frame. Never throws.
  virtual Status next(Frame& frame) = 0;
};

}  // namespace stridecam
