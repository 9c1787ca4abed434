#include "algo/track/belt_floor.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace stridecam {

Status BeltFloor::configure(int width_px, float release_px_per_frame) {
  if (width_px <= 0 || width_px > 4096 || !(release_px_per_frame >= 0)) {
    return Status::error(StatusCode::kInvalidArgument, "belt floor: bad configuration");
  }
  width_ = width_px;
  release_px_per_frame_ = release_px_per_frame;
  lowest_.assign(static_cast<std::size_t>(width_px), -1.0F);
  reset();
  return Status::ok();
}

void BeltFloor::reset() {
  std::fill(lowest_.begin(), lowest_.end(), -1.0F);
  slope_ = 0;
}

void BeltFloor::observe(const BitMaskView& silhouette, RowRange rows, float slope) {
  if (width_ == 0 || rows.first >= rows.last) return;
  slope_ = std::isfinite(slope) ? slope : 0.0F;
  for (float& row : lowest_)
    if (row >= 0) row -= release_px_per_frame_;
  // Each column's lowest set pixel: rows from the bottom up, a word at a time.
  const int words = (width_ + 63) / 64;
  std::uint64_t found[4096 / 64] = {};
  for (int y = rows.last - 1; y >= rows.first; --y) {
    const std::uint64_t* r = silhouette.row(y);
    for (int w = 0; w < words; ++w) {
      std::uint64_t fresh = r[w] & ~found[w];
      found[w] |= fresh;
      while (fresh != 0) {
        const int x = 64 * w + std::countr_zero(fresh);
        fresh &= fresh - 1;
        float& row = lowest_[static_cast<std::size_t>(x)];
        if (static_cast<float>(y) > row) row = static_cast<float>(y);
      }
    }
  }
}

FloorLine BeltFloor::line() const {
  FloorLine line;
  line.slope = slope_;
  line.pivot_x = 0.5F * static_cast<float>(width_);
  for (int x = 0; x < width_; ++x) {
    const float row = lowest_[static_cast<std::size_t>(x)];
    if (row < 0) continue;
    line.row = std::max(line.row, row - slope_ * (static_cast<float>(x) - line.pivot_x));
  }
  return line;
}

}  // namespace stridecam
