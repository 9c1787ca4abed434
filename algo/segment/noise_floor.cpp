#include "algo/segment/noise_floor.hpp"

#include <algorithm>
#include <cmath>

#include "algo/core/neon.hpp"
#include "algo/segment/background_model.hpp"

namespace stridecam {
namespace {

// A block's level rises at once with the encoder's noise (an intra frame,
// motion) and falls back over about a second at 120 fps.
constexpr float kRise = 0.5F;
constexpr float kFall = 1.0F / 128.0F;
// A block needs this many visible samples (of its 64) to measure itself.
constexpr int kMinSamples = 16;

}  // namespace

void keep_above_floor_row_scalar(const std::uint8_t* contrast, const std::uint8_t* floor, int count,
                                 std::uint8_t* foreground) {
  for (int i = 0; i < count; ++i)
    foreground[i] = contrast[i] >= floor[i] ? foreground[i] : 0;
}

void keep_above_floor_row_neon(const std::uint8_t* contrast, const std::uint8_t* floor, int count,
                               std::uint8_t* foreground) {
  int i = 0;
  for (; i + 16 <= count; i += 16) {
    const uint8x16_t keep = vcgeq_u8(vld1q_u8(contrast + i), vld1q_u8(floor + i));
    vst1q_u8(foreground + i, vandq_u8(vld1q_u8(foreground + i), keep));
  }
  keep_above_floor_row_scalar(contrast + i, floor + i, count - i, foreground + i);
}

Status BlockNoise::configure(int width, int height, float floor_per_level, int min_floor) {
  if (width < 1 || height < 1 || !(floor_per_level >= 0.0F) || min_floor < 0 || min_floor > 255)
    return Status::error(StatusCode::kInvalidArgument, "bad noise floor configuration");
  width_ = width;
  height_ = height;
  blocks_x_ = (width + kBlockPx - 1) / kBlockPx;
  blocks_y_ = (height + kBlockPx - 1) / kBlockPx;
  floor_per_level_ = floor_per_level;
  min_floor_ = min_floor;
  level_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, 0.0F);
  floor_.assign(level_.size(), static_cast<std::uint8_t>(min_floor));
  return Status::ok();
}

void BlockNoise::reset() {
  std::fill(level_.begin(), level_.end(), 0.0F);
  std::fill(floor_.begin(), floor_.end(), static_cast<std::uint8_t>(min_floor_));
}

void BlockNoise::update(const std::uint8_t* contrast, const std::uint8_t* gate) {
  // Every other pixel of every other row: 64 samples a block.
  float visible_sum = 0.0F;
  int visible_blocks = 0;
  for (int by = 0; by < blocks_y_; ++by) {
    for (int bx = 0; bx < blocks_x_; ++bx) {
      int sum = 0, n = 0;
      const int y1 = std::min(height_, (by + 1) * kBlockPx),
                x1 = std::min(width_, (bx + 1) * kBlockPx);
      for (int y = by * kBlockPx; y < y1; y += 2) {
        const std::size_t row = static_cast<std::size_t>(y) * width_;
        for (int x = bx * kBlockPx; x < x1; x += 2) {
          if (gate[row + x] != kGateOpen) continue;
          sum += contrast[row + x];
          ++n;
        }
      }
      float& level = level_[static_cast<std::size_t>(by * blocks_x_ + bx)];
      if (n < kMinSamples) {
        level = -1.0F - std::fabs(level);  // marked: filled in below
        continue;
      }
      const float measured = static_cast<float>(sum) / static_cast<float>(n);
      level += (measured > level ? kRise : kFall) * (measured - level);
      visible_sum += level;
      ++visible_blocks;
    }
  }
  const float frame_level =
      visible_blocks ? visible_sum / static_cast<float>(visible_blocks) : 0.0F;
  for (std::size_t b = 0; b < level_.size(); ++b) {
    float& level = level_[b];
    if (level < 0.0F) {  // covered: towards the frame's level, never below its own past
      const float own = -level - 1.0F;
      level = std::max(own + kFall * (frame_level - own), frame_level);
    }
    const float floor = std::round(floor_per_level_ * level);
    floor_[b] =
        static_cast<std::uint8_t>(std::clamp(floor, static_cast<float>(min_floor_), 255.0F));
  }
}

void BlockNoise::floor_row(int y, std::uint8_t* out) const {
  const std::uint8_t* blocks = floor_.data() + static_cast<std::size_t>(y / kBlockPx) * blocks_x_;
  for (int bx = 0; bx < blocks_x_; ++bx) {
    const int x0 = bx * kBlockPx, n = std::min(kBlockPx, width_ - x0);
    std::fill_n(out + x0, n, blocks[bx]);
  }
}

}  // namespace stridecam
