#include "algo/segment/belt_slope_from_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace stridecam {
namespace {

constexpr int kBinsPerPx = 2;
// A line's band: 2 px of intercepts (an edge's rows step along a slanted line).
constexpr int kBandBins = 4;

}  // namespace

Status SceneSlopeFinder::configure(int width_px, int height_px) {
  if (width_px < 16 || height_px < 16 || width_px > 4096 || height_px > 4096) {
    return Status::error(StatusCode::kInvalidArgument, "scene slope: size %dx%d is out of range",
                         width_px, height_px);
  }
  width_ = width_px;
  height_ = height_px;
  slopes_ = 2 * static_cast<int>(kMaxSceneSlope / kSceneSlopeStep + 0.5F) + 1;
  // Intercepts at the image's centre column span the rows plus the steepest
  // line's rise over half the width, both ways.
  intercepts_ = (height_px + 2 * static_cast<int>(
                                     kMaxSceneSlope * 0.5F * static_cast<float>(width_px) + 2.0F)) *
                kBinsPerPx;
  votes_.assign(static_cast<std::size_t>(slopes_) * static_cast<std::size_t>(intercepts_), 0);
  lengths_.assign(votes_.size(), 0);
  return Status::ok();
}

std::optional<float> SceneSlopeFinder::find(ConstGrayView luma, int min_step,
                                            float min_length_fraction) {
  if (width_ == 0 || !luma.same_size(width_, height_)) return std::nullopt;
  std::fill(votes_.begin(), votes_.end(), 0);
  std::fill(lengths_.begin(), lengths_.end(), 0U);
  const float pivot = 0.5F * static_cast<float>(width_);
  const float shift = kMaxSceneSlope * pivot + 2.0F;
  const int half = slopes_ / 2;
  const auto step_at = [&](int x, int y) {
    if (y < 1 || y + 1 >= height_) return 0;
    return luma.data[std::ptrdiff_t{y + 1} * luma.stride + x] -
           luma.data[std::ptrdiff_t{y - 1} * luma.stride + x];
  };
  for (int y = 1; y + 1 < height_; ++y) {
    const std::uint8_t* row = luma.data + std::ptrdiff_t{y} * luma.stride;
    for (int x = 1; x + 1 < width_; ++x) {
      const int dy = step_at(x, y);
      const int dx = row[x + 1] - row[x - 1];
      // Near-horizontal edges only (the step mostly vertical), at their
      // centre: the column's largest step of the edge, so a blurred edge
      // votes once per column.
      if (std::abs(dy) < min_step || 4 * std::abs(dx) > std::abs(dy)) continue;
      if (std::abs(step_at(x, y - 1)) > std::abs(dy) || std::abs(step_at(x, y + 1)) >= std::abs(dy))
        continue;
      const float dxc = static_cast<float>(x) - pivot;
      for (int k = 0; k < slopes_; ++k) {
        const float slope = static_cast<float>(k - half) * kSceneSlopeStep;
        const float c = static_cast<float>(y) - slope * dxc + shift;
        const int bin = static_cast<int>(c * kBinsPerPx);
        if (bin < 0 || bin >= intercepts_) continue;
        const std::size_t at = static_cast<std::size_t>(k) * intercepts_ + bin;
        votes_[at] += dy;  // signed: one edge's steps agree, crossing edges' cancel
        ++lengths_[at];
      }
    }
  }
  // Each slope's best band of kBandBins intercept bins.
  int best_k = half;
  std::int64_t best_votes = -1;
  std::uint32_t best_length = 0;
  for (int k = 0; k < slopes_; ++k) {
    const std::int32_t* v = votes_.data() + static_cast<std::size_t>(k) * intercepts_;
    const std::uint32_t* n = lengths_.data() + static_cast<std::size_t>(k) * intercepts_;
    std::int64_t run = 0;
    std::uint32_t count = 0;
    for (int i = 0; i < intercepts_; ++i) {
      run += v[i];
      count += n[i];
      if (i >= kBandBins) {
        run -= v[i - kBandBins];
        count -= n[i - kBandBins];
      }
      const std::int64_t score = run < 0 ? -run : run;
      if (score > best_votes ||
          (score == best_votes && std::abs(k - half) < std::abs(best_k - half))) {
        best_votes = score;
        best_k = k;
        best_length = count;
      }
    }
  }
  if (static_cast<float>(best_length) < min_length_fraction * static_cast<float>(width_))
    return std::nullopt;
  return static_cast<float>(best_k - half) * kSceneSlopeStep;
}

}  // namespace stridecam
