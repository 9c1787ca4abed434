#include "algo/segment/noise_floor.hpp"

#include <algorithm>
#include <cmath>

#include "algo/core/neon.hpp"
#include "algo/segment/background_model.hpp"

namespace stridecam {
namespace {

// The share of a block's background samples that may lie above its level,
// and the level's step (contrast units) per frame when none does: it rises
// by (share above / kTailFraction - 1) steps, up to kMaxRiseSteps.
constexpr float kTailFraction = 0.02F;
constexpr float kStepAt120Hz = 0.25F;
// At most this many steps up a frame: fast while the runner is found (the
// gate and the silhouette keep him out of the samples), slowly while he is
// not, so a faint runner who enters where the gate is open is found and
// gated before his own difference could lift the floor above him.
constexpr float kMaxRiseSteps = 48.0F;
constexpr float kMaxUngatedRiseSteps = 4.0F;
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

Status BlockNoise::configure(int width, int height, float floor_per_level, int min_floor,
                             int max_floor, float frame_rate_hz) {
  if (width < 1 || height < 1 || !(floor_per_level >= 0.0F) || min_floor < 0 ||
      max_floor < min_floor || max_floor > 255 || !(frame_rate_hz > 0.0F))
    return Status::error(StatusCode::kInvalidArgument, "bad noise floor configuration");
  width_ = width;
  height_ = height;
  blocks_x_ = (width + kBlockPx - 1) / kBlockPx;
  blocks_y_ = (height + kBlockPx - 1) / kBlockPx;
  floor_per_level_ = floor_per_level;
  min_floor_ = min_floor;
  step_ = kStepAt120Hz * std::min(4.0F, 120.0F / frame_rate_hz);  // the same per second at any rate
  max_floor_ = max_floor;
  level_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, 0.0F);
  floor_.assign(level_.size(), static_cast<std::uint8_t>(min_floor));
  return Status::ok();
}

void BlockNoise::reset() {
  std::fill(level_.begin(), level_.end(), 0.0F);
  std::fill(floor_.begin(), floor_.end(), static_cast<std::uint8_t>(min_floor_));
}

void BlockNoise::update(const std::uint8_t* contrast, const std::uint8_t* gate,
                        const std::uint8_t* silhouette, bool runner_gated) {
  const int c = kClearancePx;
  const auto clear = [&](int x, int y) {
    const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
    if (gate[i] == kGateOpen) return true;
    if (x < c || y < c || x + c >= width_ || y + c >= height_) return false;
    const std::size_t dy = static_cast<std::size_t>(c) * width_;
    return (silhouette[i] | silhouette[i - c] | silhouette[i + c] | silhouette[i - dy] |
            silhouette[i + dy]) == 0;
  };
  // Every other pixel of every other row: 64 samples a block. Each block's
  // level tracks the (1 - kTailFraction) quantile of its differences
  // (stochastic approximation): it rises fast when more samples exceed it,
  // and falls slowly when fewer do. A quantile, not a mean, because the
  // encoder's noise is a few large blotches among many untouched pixels.
  float visible_sum = 0.0F;
  int visible_blocks = 0;
  for (int by = 0; by < blocks_y_; ++by) {
    for (int bx = 0; bx < blocks_x_; ++bx) {
      float& level = level_[static_cast<std::size_t>(by * blocks_x_ + bx)];
      const int threshold = static_cast<int>(level);
      int above = 0, n = 0;
      const int y1 = std::min(height_, (by + 1) * kBlockPx);
      const int x1 = std::min(width_, (bx + 1) * kBlockPx);
      for (int y = by * kBlockPx; y < y1; y += 2) {
        const std::size_t row = static_cast<std::size_t>(y) * width_;
        for (int x = bx * kBlockPx; x < x1; x += 2) {
          if (!clear(x, y)) continue;
          above += contrast[row + x] > threshold;
          ++n;
        }
      }
      if (n < kMinSamples) {
        level = -1.0F - level;  // marked: filled in below
        continue;
      }
      const float excess = static_cast<float>(above) / static_cast<float>(n) - kTailFraction;
      const float top = static_cast<float>(max_floor_) / std::max(floor_per_level_, 0.01F);
      const float most = runner_gated ? kMaxRiseSteps : kMaxUngatedRiseSteps;
      level = std::clamp(level + step_ * std::min(excess / kTailFraction, most), 0.0F, top);
      visible_sum += level;
      ++visible_blocks;
    }
  }
  const float frame_level =
      visible_blocks ? visible_sum / static_cast<float>(visible_blocks) : 0.0F;
  for (std::size_t b = 0; b < level_.size(); ++b) {
    float& level = level_[b];
    if (level < 0.0F) {  // covered: the frame's level, or its own while that falls
      const float own = -level - 1.0F;
      level = std::max(frame_level, own - step_);
    }
    const float floor = std::round(floor_per_level_ * level);
    floor_[b] = static_cast<std::uint8_t>(
        std::clamp(floor, static_cast<float>(min_floor_), static_cast<float>(max_floor_)));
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
