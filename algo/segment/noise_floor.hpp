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
  // `floor_per_level`: the floor is this multiple of a block's mean
  // difference; `min_floor`: the floor never falls below it (contrast units).
  Status configure(int width, int height, float floor_per_level, int min_floor);
  void reset();
  // One frame: `contrast` = each pixel's difference from the background (the
  // model's contrast plane), `gate` = the segmenter's gate (open = away from
  // the runner). Both dense, width x height.
  void update(const std::uint8_t* contrast, const std::uint8_t* gate);
  // The floor of row y, one byte per pixel, into `out` (width bytes).
  void floor_row(int y, std::uint8_t* out) const;
  float level(int bx, int by) const {
    return level_[static_cast<std::size_t>(by * blocks_x_ + bx)];
  }

 private:
  int width_ = 0, height_ = 0, blocks_x_ = 0, blocks_y_ = 0;
  float floor_per_level_ = 3.0F;
  int min_floor_ = 0;
  std::vector<float> level_;         // per block: mean |difference|, contrast units
  std::vector<std::uint8_t> floor_;  // per block: the floor, contrast units
};

}  // namespace stridecam
