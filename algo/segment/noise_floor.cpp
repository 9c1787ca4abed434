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
// A block needs this many visible samples (of its 32) to measure itself.
constexpr int kMinSamples = 8;

bool inside_any(std::span<const BlockNoise::KeepOut> discs, int x, int y) {
  for (const BlockNoise::KeepOut& d : discs) {
    const float dx = static_cast<float>(x) - d.x, dy = static_cast<float>(y) - d.y;
    if (dx * dx + dy * dy <= d.radius * d.radius) return true;
  }
  return false;
}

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
  above_.assign(static_cast<std::size_t>(blocks_x_), 0);
  count_.assign(static_cast<std::size_t>(blocks_x_), 0);
  threshold_.assign(static_cast<std::size_t>(blocks_x_), 0);
  samples_.assign(static_cast<std::size_t>((width + kSampleColumns - 1) / kSampleColumns) *
                      static_cast<std::size_t>((height + kSampleRows - 1) / kSampleRows),
                  0);
  floor_.assign(level_.size(), static_cast<std::uint8_t>(min_floor));
  return Status::ok();
}

void BlockNoise::reset() {
  std::fill(level_.begin(), level_.end(), 0.0F);
  std::fill(floor_.begin(), floor_.end(), static_cast<std::uint8_t>(min_floor_));
}

void BlockNoise::mark_samples(const std::uint8_t* gate, const std::uint8_t* silhouette,
                              Rows closable, std::span<const KeepOut> keep_out) {
  const int c = kClearancePx;
  const std::size_t dy = static_cast<std::size_t>(c) * width_;
  std::fill(samples_.begin(), samples_.end(), 1);
  const int grid_width = (width_ + kSampleColumns - 1) / kSampleColumns;
  // The first sample row and column at or after the box's start.
  const int y_first = (std::max(0, closable.y0) + kSampleRows - 1) / kSampleRows * kSampleRows;
  const int x_first =
      (std::max(0, closable.x0) + kSampleColumns - 1) / kSampleColumns * kSampleColumns;
  const int y_end = std::min(height_, closable.y1), x_end = std::min(width_, closable.x1);
  for (int y = y_first; y < y_end; y += kSampleRows) {
    std::uint8_t* out = samples_.data() + static_cast<std::size_t>(y / kSampleRows) * grid_width +
                        x_first / kSampleColumns;
    for (int x = x_first; x < x_end; x += kSampleColumns) {
      const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
      bool clear = gate[i] == kGateOpen;
      if (!clear && x >= c && y >= c && x + c < width_ && y + c < height_) {
        clear = (silhouette[i] | silhouette[i - c] | silhouette[i + c] | silhouette[i - dy] |
                 silhouette[i + dy]) == 0;
      }
      *out++ = clear && !inside_any(keep_out, x, y);
    }
  }
}

void BlockNoise::update(const std::uint8_t* contrast, const BlockNoise& samples, bool runner_gated,
                        int frames) {
  const float step = step_ * static_cast<float>(std::max(1, frames));
  // Each block's level tracks the (1 - kTailFraction) quantile of its
  // differences (stochastic approximation): it rises fast when more samples
  // exceed it, and falls slowly when fewer do. A quantile, not a mean,
  // because the encoder's noise is a few large blotches among many untouched
  // pixels.
  const int grid_width = (width_ + kSampleColumns - 1) / kSampleColumns;
  constexpr int kPerBlockRow = kBlockPx / kSampleColumns;  // samples of a block in a row
  const std::uint8_t* marks = samples.samples_.data();
  float visible_sum = 0.0F;
  int visible_blocks = 0;
  for (int by = 0; by < blocks_y_; ++by) {
    // Counts along the sample rows of this band of blocks, block by block.
    std::fill(above_.begin(), above_.end(), 0);
    std::fill(count_.begin(), count_.end(), 0);
    for (int bx = 0; bx < blocks_x_; ++bx)
      threshold_[static_cast<std::size_t>(bx)] = static_cast<std::uint8_t>(
          std::min(255.0F, level_[static_cast<std::size_t>(by * blocks_x_ + bx)]));
    const int y1 = std::min(height_, (by + 1) * kBlockPx);
    for (int y = by * kBlockPx; y < y1; y += kSampleRows) {
      const std::uint8_t* row = contrast + static_cast<std::size_t>(y) * width_;
      const std::uint8_t* mark = marks + static_cast<std::size_t>(y / kSampleRows) * grid_width;
      for (int g = 0; g < grid_width; ++g) {
        const auto b = static_cast<std::size_t>(g / kPerBlockRow);
        const int m = mark[g];
        above_[b] += m & static_cast<int>(row[g * kSampleColumns] > threshold_[b]);
        count_[b] += m;
      }
    }
    for (int bx = 0; bx < blocks_x_; ++bx) {
      float& level = level_[static_cast<std::size_t>(by * blocks_x_ + bx)];
      const int n = count_[static_cast<std::size_t>(bx)],
                above = above_[static_cast<std::size_t>(bx)];
      if (n < kMinSamples) {
        level = -1.0F - level;  // marked: filled in below
        continue;
      }
      const float excess = static_cast<float>(above) / static_cast<float>(n) - kTailFraction;
      const float top = static_cast<float>(max_floor_) / std::max(floor_per_level_, 0.01F);
      const float most = runner_gated ? kMaxRiseSteps : kMaxUngatedRiseSteps;
      level = std::clamp(level + step * std::min(excess / kTailFraction, most), 0.0F, top);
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
      level = std::max(frame_level, own - step);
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
