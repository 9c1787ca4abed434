// The cues the segmenter adds to the mixture's per-pixel classification:
// the fringe test (drops the pixel a contrasty runner spreads by) and the
// texture test (adds pixels where the background's grain is covered).
#include <algorithm>
#include <array>

#include "algo/segment/cue_kernels.hpp"
#include "algo/segment/segmenter.hpp"
#include "algo/segment/segmenter_stages.hpp"

namespace stridecam {
using namespace segmenter_detail;  // NOLINT(google-build-using-namespace)

void Segmenter::refresh_background_edges(int first_row, int rows) {
  const int y0 = std::clamp(first_row, 0, height_), y1 = std::clamp(first_row + rows, y0, height_);
  if (y0 == y1) return;
  // The Sobel rows [y0, y1) read the background rows one beyond on each side.
  const int from = std::max(0, y0 - 1), to = std::min(height_, y1 + 1);
  const auto mean = model_.mean0();
  for (int y = from; y < to; ++y) {
    const std::ptrdiff_t row = std::ptrdiff_t{y} * width_;
    mean_to_luma_row_neon(mean.data() + row, width_, background_luma_.data() + row);
  }
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* out = background_edges_.data() + std::ptrdiff_t{y} * width_;
    if (y == 0 || y + 1 == height_) {
      std::fill(out, out + width_, 0);
      continue;
    }
    const std::uint8_t* row = background_luma_.data() + std::ptrdiff_t{y} * width_;
    gradient_row_neon(row - width_, row, row + width_, width_, out);
  }
}

// Once per background learnt (a few million instructions at 320x180, not
// per frame).
void Segmenter::measure_scene_slope() {
  scene_slope_ = scene_slope_finder_.find({background_luma_.data(), width_, height_, width_});
}

void Segmenter::calibrate_texture_threshold(bool from_noise) {
  const int configured = std::clamp(config_.texture_min_drop, 1, 255);
  texture_min_drop_ = static_cast<std::uint8_t>(configured);
  if (!from_noise || height_ < 3) return;
  // How far the empty scene's edges fall below the background's by noise alone.
  std::array<int, 256> drops{};
  int pixels = 0;
  for (int y = 1; y + 1 < height_; ++y) {
    const std::ptrdiff_t row = std::ptrdiff_t{y} * width_;
    const std::uint8_t* input = model_input_.data() + row;
    gradient_row_neon(input - width_, input, input + width_, width_, frame_edges_.data());
    for (int x = 1; x + 1 < width_; ++x) {
      ++drops[static_cast<std::size_t>(
          std::max(0, background_edges_[row + x] -
                          std::min(255, frame_edges_[static_cast<std::size_t>(x)] * 3 / 2)))];
      ++pixels;
    }
  }
  const auto allowed =
      static_cast<int>(config_.texture_noise_fraction * static_cast<float>(pixels));
  // The lowest threshold (not below the configured one) that at most `allowed` drops reach.
  int threshold = 256, reached = 0;
  while (threshold - 1 >= configured &&
         reached + drops[static_cast<std::size_t>(threshold - 1)] <= allowed) {
    reached += drops[static_cast<std::size_t>(--threshold)];
  }
  texture_min_drop_ = static_cast<std::uint8_t>(std::min(threshold, 255));
}

// In the band where shadows fall a shadow also dims the floor's texture, by
// the same ratio as its luma. There the texture cue compares the frame's
// edges with the background's scaled by that ratio: a shadow (texture and
// luma dimmed alike) is no cue, while the near shoe on the belt, as light as
// the wall behind it and only seen by its texture, still is. The previous
// rule (the cue wherever luma >= 67 % of the background's) let the belt
// under a stance foot, shadowed to ~70 %, join the silhouette two rows below
// the sole, which dropped the floor and tipped the foot ~8 degrees.
void Segmenter::keep_cue_outside_dark_shadow(int y, int x_begin, int count) {
  const std::ptrdiff_t row = std::ptrdiff_t{y} * width_ + x_begin;
  const std::uint8_t* input = model_input_.data() + row;
  const std::uint8_t* background = background_luma_.data() + row;
  const std::uint8_t* background_edges = background_edges_.data() + row;
  const std::uint8_t* edges = frame_edges_.data() + x_begin;
  std::uint8_t* raw = raw_.data() + row;
  for (int i = 0; i < count; ++i) {
    if (cue_row_[static_cast<std::size_t>(i)] == 0) continue;
    if (input[i] < background[i]) {
      // Background edges dimmed like the luma: bg_edges * input / bg.
      const int dimmed = background[i] > 0 ? background_edges[i] * input[i] / background[i] : 0;
      if (dimmed - (edges[i] + edges[i] / 2) < texture_min_drop_) continue;
    }
    raw[i] = 0xFF;
  }
}

// In the rim rows above the shadow band, where the soles meet the floor, the
// texture cue is two-sided (two_sided_texture_cue_row_neon): with the central
// difference the row just below a landing foot's sole joined the silhouette
// over the deck's edge, and the foot touched down a row early (near-foot
// strikes ~16 ms early on the nominal clip).
void Segmenter::add_two_sided_texture_cue(int y, const PixelBox& near) {
  const std::ptrdiff_t at = std::ptrdiff_t{y} * width_ + near.x0;
  const std::uint8_t* input = model_input_.data() + at;
  const std::uint8_t* background = background_luma_.data() + at;
  two_sided_texture_cue_row_neon({input - width_, input, input + width_},
                                 {background - width_, background, background + width_},
                                 near.width(), texture_min_drop_, rim_scratch_.data(),
                                 raw_.data() + at);
}

void Segmenter::add_cues() {
  if (config_.reject_fringe) {
    for (int y = 0; y < height_; ++y) {
      const std::ptrdiff_t at = std::ptrdiff_t{y} * width_;
      brighter_row_neon(model_input_.data() + at, background_luma_.data() + at, width_,
                        brighter_.data() + at);
    }
    for (int y = 1; y + 1 < height_; ++y) {
      const std::uint8_t* c = contrast_.data() + std::ptrdiff_t{y} * width_;
      const std::uint8_t* b = brighter_.data() + std::ptrdiff_t{y} * width_;
      reject_fringe_row_neon(
          {c - width_, c, c + width_}, {b - width_, b, b + width_}, width_,
          static_cast<std::uint8_t>(std::clamp(config_.fringe_ratio_sixteenths, 0, 16)),
          raw_.data() + std::ptrdiff_t{y} * width_);
    }
  }
  if (!config_.texture_cue) return;
  // The model adapts slowly: a few rows a frame keep its edges current.
  refresh_background_edges(edge_refresh_row_, kBackgroundEdgeRowsPerFrame);
  edge_refresh_row_ += kBackgroundEdgeRowsPerFrame;
  if (edge_refresh_row_ >= height_) edge_refresh_row_ = 0;
  if (!zone_valid_ || frames_since_runner_ != 0) return;  // only beside a runner just seen
  const int margin = std::max(0, config_.texture_margin_px);
  const PixelBox near = runner_box_.grown(margin, margin).clipped({1, 1, width_ - 1, height_ - 1});
  if (near.empty()) return;
  // Edges on columns [x0 - 1, x1 + 1): its outputs x0 .. x1 - 1 are whole.
  const int x0 = near.x0 - 1, n = near.width() + 2;
  for (int y = near.y0; y < near.y1; ++y) {
    if (y >= shadow_rim_begin_ && y < shadow_row_begin_) {
      add_two_sided_texture_cue(y, near);
      continue;
    }
    const std::ptrdiff_t row = std::ptrdiff_t{y} * width_;
    const std::uint8_t* input = model_input_.data() + row + x0;
    gradient_row_neon(input - width_, input, input + width_, n, frame_edges_.data() + x0);
    const bool shadow_band = y >= shadow_row_begin_ && y < shadow_row_end_;
    std::uint8_t* out = shadow_band ? cue_row_.data() : raw_.data() + row + near.x0;
    if (shadow_band) std::fill_n(out, near.width(), std::uint8_t{0});
    texture_cue_row_neon(background_edges_.data() + row + near.x0, frame_edges_.data() + near.x0,
                         near.width(), texture_min_drop_, out);
    if (shadow_band) keep_cue_outside_dark_shadow(y, near.x0, near.width());
  }
}

}  // namespace stridecam
