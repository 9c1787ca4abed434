// Frames with their truth masks for the benchmarks: a synthetic clip rendered
// in memory by the generator's library (no media on disk), a generated clip
// directory (video.y4m + masks.y4m, what callgrind reads), or a plain video
// without truth. Luma only: the Y plane, as the camera delivers it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "tests/synth/generator.hpp"

namespace stridecam::bench {

struct ClipFrame {
  ConstGrayView luma;    // full clip resolution
  ConstGrayView u, v;    // its 4:2:0 chroma (empty: luma only)
  ConstGrayView truth;   // 255 = runner; empty view when the clip has no truth
  ConstGrayView shadow;  // 255 = the runner's cast shadow; empty when not known
};

class ClipFrames {
 public:
  virtual ~ClipFrames() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual double fps() const = 0;
  virtual int frame_count() const = 0;  // -1 when unknown
  // kEndOfStream after the last frame.
  virtual Status next(ClipFrame& frame) = 0;
};

Result<std::unique_ptr<ClipFrames>> render_clip(const synth::ClipOptions& options);
Result<std::unique_ptr<ClipFrames>> open_clip_directory(const std::filesystem::path& dir);
Result<std::unique_ptr<ClipFrames>> open_plain_video(const std::string& path);

}  // namespace stridecam::bench
