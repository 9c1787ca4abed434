// The noise a video encoder adds, learnt from the frame's static parts: an
// H.264 clip of the empty treadmill is almost noiseless (its blocks are
// skipped), so the limits learnt then are far below the blotches the encoder
// makes once the runner moves. Each 16 x 16 block keeps a robust level of the
// difference from the background over the pixels that are away from the
// runner (gate open); a luma difference below a multiple of its block's level
// is noise, not runner. Blocks the runner covers take the level of the
// frame's visible blocks. The segmenter does not need to know the codec: a
// clean camera gives a low level and the floor falls away.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam {

// fg[i] = contrast[i] >= floor[i] ? fg[i] : 0, one row.
void keep_above_floor_row_scalar(const std::uint8_t* contrast, const std::uint8_t* floor, int count,
                                 std::uint8_t* foreground);
void keep_above_floor_row_neon(const std::uint8_t* contrast, const std::uint8_t* floor, int count,
                               std::uint8_t* foreground);

class BlockNoise {
 public:
  static constexpr int kBlockPx = 16;
  // `floor_per_level`: the floor is this multiple of a block's level;
  // `min_floor` and `max_floor` bound it (contrast units). The bound above
  // keeps a runner who enters a block of open gate (the first frames, a
  // missed limb) from raising its floor above himself for good.
  Status configure(int width, int height, float floor_per_level, int min_floor, int max_floor,
                   float frame_rate_hz);
  void reset();
  // The samples (every kSampleColumns-th pixel of every kSampleRows-th row,
  // 32 a block) that show background this frame: where `gate` (the
  // segmenter's gate) is open, or no pixel of `silhouette` (the last
  // silhouette, nonzero = runner) lies within kClearancePx; the encoder's
  // blotches gather around the moving runner, inside the zone the gate
  // closes. Dense planes, width x height. Marked once a frame, for every
  // BlockNoise of the same size (update's `samples`). The gate is open
  // outside columns [x0, x1) of rows [y0, y1) (`closable`: the segmenter
  // closes it only around the runner), so only there is it looked at.
  struct Rows {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  // A disc where the runner is known to be whatever the silhouette shows
  // (the tracked pose's feet): no sample inside it is background, so a part
  // the silhouette missed cannot raise its own floor.
  struct KeepOut {
    float x = 0, y = 0, radius = 0;  // processing pixels
  };
  static constexpr int kClearancePx = 3;
  static constexpr int kSampleColumns = 4;
  static constexpr int kSampleRows = 2;
  void mark_samples(const std::uint8_t* gate, const std::uint8_t* silhouette, Rows closable,
                    std::span<const KeepOut> keep_out = {});
  // Read access for tests: the marks, row-major over the sample grid.
  std::span<const std::uint8_t> samples() const { return samples_; }
  // One frame: `contrast` = each pixel's difference from the background (the
  // model's contrast plane, dense), at the samples `samples` marked.
  // `runner_gated`: the last frame found the runner (the gate holds him), so
  // the levels may rise fast. `frames`: the frames since the last update
  // (its steps are that many times larger).
  void update(const std::uint8_t* contrast, const BlockNoise& samples, bool runner_gated,
              int frames = 1);
  // The floor of row y, one byte per pixel, into `out` (width bytes).
  void floor_row(int y, std::uint8_t* out) const;

 private:
  int width_ = 0, height_ = 0, blocks_x_ = 0, blocks_y_ = 0;
  float floor_per_level_ = 3.0F;
  int min_floor_ = 0, max_floor_ = 255;
  float step_ = 0.25F;                 // the level's step per frame (kStepAt120Hz at 120 fps)
  std::vector<float> level_;           // per block: mean |difference|, contrast units
  std::vector<std::uint8_t> floor_;    // per block: the floor, contrast units
  std::vector<std::uint8_t> samples_;  // mark_samples: 1 = a background sample
  std::vector<int> above_, count_;     // update's counts for one band of blocks
  std::vector<std::uint8_t> threshold_;
};

}  // namespace stridecam
