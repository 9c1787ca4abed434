// The per-frame stages of the segmenter after the background model:
// clean-up, the runner's blob, holes, the output maps and the next gate.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "algo/segment/bit_morphology.hpp"
#include "algo/segment/cue_kernels.hpp"
#include "algo/segment/mask_kernels.hpp"
#include "algo/segment/segmenter.hpp"
#include "algo/segment/segmenter_stages.hpp"

namespace stridecam {
using namespace segmenter_detail;  // NOLINT(google-build-using-namespace)

void Segmenter::take_brightness_reference() {
  gain_ = 1.0F;
  offset_ = 0.0F;
  model_.set_input_transform(gain_, offset_);
  const auto mean = model_.mean0();
  std::size_t k = 0;
  for (int y = 0; y < height_; y += kBrightnessGridStep)
    for (int x = 0; x < width_; x += kBrightnessGridStep)
      reference_[k++] = static_cast<std::uint8_t>(
          std::clamp((mean[static_cast<std::size_t>(y) * width_ + x] + 64) >> 7, 0, 255));
}

// Background pixels that may teach the model and still look like the learned
// background (within 25 %) after the current transform give a least-squares
// line between the two, and the transform becomes the one that maps the
// frame onto the reference (reference = a x value + b). A camera's luma is not
// proportional to the light: video levels start at 16 and a sensor has a
// black level, so a change of exposure or light moves dark and bright pixels
// by different ratios. With the gain alone (the ratio of the sums) the
// generator's lighting-drift clip left the dark belt under the runner, which
// the model may not learn, 3 % brighter than its mean at 18 % less light,
// and the belt joined the silhouette ahead of the feet. Where the visible
// background spans too few levels to tell an offset from a gain, only the
// gain moves.
namespace {

// reference = a x value + b by least squares over the samples whose `keep`
// is set, fitted as value = c x reference + d on the reference (the learned
// means, nearly noiseless: fitted the other way, the frame's noise would
// bias the gain low), then inverted. Where the samples span too few levels
// to tell an offset from a gain, the gain alone. False with too few samples.
bool fit_reference(const std::vector<float>& value, const std::vector<std::uint8_t>& reference,
                   const std::vector<std::uint8_t>& keep, std::size_t count, double& a, double& b) {
  double n = 0, sum_v = 0, sum_r = 0, sum_rr = 0, sum_vr = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (!keep[k]) continue;
    const double v = value[k], r = reference[k];
    n += 1;
    sum_v += v;
    sum_r += r;
    sum_rr += r * r;
    sum_vr += v * r;
  }
  if (n < kBrightnessMinSamples || !(sum_v > 0)) return false;
  const double mean_r = sum_r / n, var_r = sum_rr / n - mean_r * mean_r;
  a = sum_r / sum_v;
  b = 0;
  if (var_r >= kBrightnessMinSpread * kBrightnessMinSpread) {
    const double c = (sum_vr / n - mean_r * (sum_v / n)) / var_r;
    if (c > 0.25) {
      a = 1.0 / c;
      b = mean_r - a * (sum_v / n);
    }
  }
  return true;
}

}  // namespace

// This frame's brightness, before it is classified (mains flicker changes it
// from one frame to the next), from the background pixels away from the
// runner's zone (the gate) that still look like the learned background
// (within 25 %) after the current transform. A runner the gate does not hold
// yet (one who just entered, a passer-by) is among them, so the line is
// fitted twice: the second time without the samples the first fit leaves
// more than 3 median residuals (at least 2 levels) off.
void Segmenter::estimate_brightness() {
  const int grid_width = (width_ + kBrightnessGridStep - 1) / kBrightnessGridStep;
  // Left out: where the runner may be now (this frame's search box while he
  // was found); if that leaves too few samples (a runner filling the frame),
  // only what last frame called foreground; if still too few (light the last
  // fit missed made most of the frame foreground), nothing.
  std::size_t count = 0;
  for (int pass = 0; pass < 3; ++pass) {
    const PixelBox runner_may_be =
        pass == 0 && frames_since_runner_ == 0 ? search_box_ : PixelBox{};
    const bool skip_foreground = pass == 1;
    count = 0;
    for (int gy = 0; gy * kBrightnessGridStep < height_; ++gy) {
      const int y = gy * kBrightnessGridStep;
      const std::size_t row = static_cast<std::size_t>(y) * width_;
      for (int gx = gy & 1; gx < grid_width; gx += 2) {
        const int x_px = gx * kBrightnessGridStep;
        const std::size_t i = row + static_cast<std::size_t>(x_px);
        const int r = reference_[static_cast<std::size_t>(gy * grid_width + gx)];
        const int x = model_input_[i];
        if (gate_[i] != kGateOpen || r < 16 || x >= 250 || runner_may_be.contains(x_px, y) ||
            (skip_foreground && raw_[i] != 0))
          continue;
        const float value = gain_ * static_cast<float>(x) + offset_;
        if (4.0F * std::fabs(value - static_cast<float>(r)) > static_cast<float>(r)) continue;
        fit_value_[count] = value;
        fit_reference_[count] = static_cast<std::uint8_t>(r);
        fit_keep_[count] = 1;
        ++count;
      }
    }
    if (count >= static_cast<std::size_t>(kBrightnessMinSamples)) break;
  }
  double a = 1, b = 0;
  if (!fit_reference(fit_value_, fit_reference_, fit_keep_, count, a, b)) return;
  for (std::size_t k = 0; k < count; ++k)
    fit_residual_[k] = static_cast<float>(
        std::fabs(a * fit_value_[k] + b - static_cast<double>(fit_reference_[k])));
  std::copy_n(fit_residual_.begin(), count, fit_scratch_.begin());
  const auto mid = fit_scratch_.begin() + static_cast<std::ptrdiff_t>(count / 2);
  std::nth_element(fit_scratch_.begin(), mid,
                   fit_scratch_.begin() + static_cast<std::ptrdiff_t>(count));
  const float inlier = std::max(2.0F, 3.0F * *mid);
  for (std::size_t k = 0; k < count; ++k)
    fit_keep_[k] = fit_residual_[k] <= inlier;
  if (!fit_reference(fit_value_, fit_reference_, fit_keep_, count, a, b)) return;
  // The transform after this frame's fit, taken whole: mains flicker at 240
  // fps alternates the light from one frame to the next, which a transform
  // approached by a fifth a frame followed by a ninth (the tune set's 240 fps
  // clip with 6 % flicker: F1 0.42, half its frames all foreground; taken
  // whole 0.93). Some 900 samples with their outliers dropped hardly jitter.
  gain_ = std::clamp(static_cast<float>(a * gain_), 0.5F, 1.99F);
  offset_ =
      std::clamp(static_cast<float>(a * offset_ + b), -kBrightnessMaxOffset, kBrightnessMaxOffset);
  model_.set_input_transform(gain_, offset_);
}

void Segmenter::track() {
  // Where the runner is searched for this frame: around his held zone.
  search_box_ = configured_roi_;
  if (config_.auto_roi && frames_since_runner_ <= kAutoRoiMemoryFrames) {
    const int margin = static_cast<int>(
        config_.auto_roi_margin_fraction *
        static_cast<float>(std::max(runner_zone().width(), runner_zone().height())));
    search_box_ = runner_zone().grown(margin, margin).clipped(configured_roi_);
  }
  // This frame's brightness first (fitted away from last frame's runner):
  // mains flicker changes it from one frame to the next.
  if (config_.compensate_brightness) estimate_brightness();
  model_.classify_and_update(model_input_.data(), gate_.data(), raw_.data(), contrast_.data(),
                             {shadow_rim_begin_, shadow_row_begin_, shadow_row_end_});
  // The background samples of the encoder-noise estimates (luma and colour).
  noise_.mark_samples(gate_.data(), silhouette_.data(),
                      {gated_box_.x0, gated_box_.y0, gated_box_.x1, gated_box_.y1},
                      std::span(keep_out_.data(), keep_out_count_));
  drop_encoder_noise();
  add_cues();
  add_colour();
  clean_up();

  select_runner(search_box_);
  if (runner_found_) fill_holes();
  frames_since_runner_ = runner_found_ ? 0 : frames_since_runner_ + 1;
  if (runner_found_) {
    track_runner_zone();
  }
  unpack_silhouette();
  prepare_gate();
}

void Segmenter::set_noise_keep_out(std::span<const BlockNoise::KeepOut> discs) {
  keep_out_count_ = std::min(discs.size(), keep_out_.size());
  std::copy_n(discs.begin(), keep_out_count_, keep_out_.begin());
}

void Segmenter::drop_encoder_noise() {
  if (!(config_.noise_floor_per_level > 0.0F)) return;
  // The luma and the colour estimates learn on alternate frames.
  if (frame_index_ % 2 == 0) noise_.update(contrast_.data(), noise_, frames_since_runner_ == 0, 2);
  for (int y = 0; y < height_; ++y) {
    const std::ptrdiff_t row = std::ptrdiff_t{y} * width_;
    if (y % BlockNoise::kBlockPx == 0) noise_.floor_row(y, floor_row_.data());
    keep_above_floor_row_neon(contrast_.data() + row, floor_row_.data(), width_, raw_.data() + row);
  }
}

// Colour is classified where the runner is searched for (this frame's
// search box); elsewhere it only has to follow slow changes of the scene, so
// a quarter of those rows learn each frame, at four times the rate.
void Segmenter::add_colour() {
  if (!frame_has_chroma_ || !chroma_.learned()) return;
  chroma_.set_gain(gain_);
  const PixelBox& box = search_box_;
  for (int y = 0; y < height_; ++y) {
    if (y % BlockNoise::kBlockPx == 0) chroma_noise_.floor_row(y, floor_row_.data());
    const bool learn_all = (y + frame_index_) % kColourLearningStride == 0;
    const bool in_rows = y >= box.y0 && y < box.y1;
    // The box's columns widened to whole vectors: a run's ragged end goes
    // through the scalar tail, which cost more than the pixels it spares.
    const int x0 = in_rows ? box.x0 / kColourVectorPx * kColourVectorPx : 0;
    const int x1 =
        in_rows
            ? std::min(width_, (box.x1 + kColourVectorPx - 1) / kColourVectorPx * kColourVectorPx)
            : 0;
    const auto run = [&](int from, int to, int rate_multiplier, std::uint8_t* foreground) {
      if (to <= from) return;
      const std::ptrdiff_t at = std::ptrdiff_t{y} * width_ + from;
      chroma_.classify(static_cast<std::size_t>(at), static_cast<std::size_t>(to - from),
                       chroma_u_.data() + at, chroma_v_.data() + at, gate_.data() + at,
                       floor_row_.data() + from, rate_multiplier, foreground + at,
                       chroma_contrast_.data() + at);
    };
    if (x1 > x0)
      std::fill_n(colour_foreground_.data() + std::ptrdiff_t{y} * width_ + x0, x1 - x0,
                  std::uint8_t{0});
    run(x0, x1, 1, colour_foreground_.data());
    if (learn_all) {
      run(0, x0, kColourLearningStride, raw_.data());
      run(x1, width_, kColourLearningStride, raw_.data());
    }
  }
  add_colour_foreground(box);
  if (frame_index_ % 2 == 1)
    chroma_noise_.update(chroma_contrast_.data(), noise_, frames_since_runner_ == 0, 2);
}

// Colour is blurrier than luma: 4:2:0 chroma is a quarter of the samples,
// and cameras and encoders filter it further (the generator's point-sampled
// chroma even sits half a luma pixel off). So the colour found in the search
// box goes through the fringe test too before it joins the luma's: a pixel
// whose colour contrast is under colour_fringe_ratio_sixteenths / 16 of its
// neighbourhood's largest is the runner's colour bled onto the background.
void Segmenter::add_colour_foreground(const PixelBox& box) {
  const int x0 = std::max(0, box.x0 / kColourVectorPx * kColourVectorPx - 1);
  const int x1 =
      std::min(width_, (box.x1 + kColourVectorPx - 1) / kColourVectorPx * kColourVectorPx + 1);
  if (x1 - x0 < 3) return;
  const std::uint8_t* zero = zero_row_.data() + x0;
  for (int y = std::max(1, box.y0); y < std::min(height_ - 1, box.y1); ++y) {
    const std::ptrdiff_t at = std::ptrdiff_t{y} * width_ + x0;
    std::uint8_t* colour = colour_foreground_.data() + at;
    if (config_.reject_fringe) {
      const std::uint8_t* c = chroma_contrast_.data() + at;
      reject_fringe_row_neon(
          {c - width_, c, c + width_}, {zero, zero, zero}, x1 - x0,
          static_cast<std::uint8_t>(std::clamp(config_.colour_fringe_ratio_sixteenths, 0, 16)),
          colour);
    }
    // Eight bytes an operation: a byte loop here cost 0.18 M instructions a frame.
    std::uint8_t* raw = raw_.data() + at;
    int i = 1;
    for (; i + 8 < x1 - x0; i += 8) {
      std::uint64_t a = 0, b = 0;
      std::memcpy(&a, raw + i, sizeof a);
      std::memcpy(&b, colour + i, sizeof b);
      a |= b;
      std::memcpy(raw + i, &a, sizeof a);
    }
    for (; i + 1 < x1 - x0; ++i)
      raw[i] |= colour[i];
  }
}

void Segmenter::clean_up() {
  const BitMaskView raw = bits(raw_bits_), clean = bits(clean_bits_), scratch = bits(scratch_bits_);
  for (int y = 0; y < height_; ++y) {
    pack_mask_row_neon(raw_.data() + std::ptrdiff_t{y} * width_, width_, raw.row(y),
                       words_per_row_);
  }
  count_filter_3x3(raw, clean, config_.min_neighbours_set);
  dilate_square(clean, scratch, config_.close_radius_px);
  erode_square(clean, scratch, config_.close_radius_px);
}

void Segmenter::track_runner_zone() {
  // Once a stride the feet reach the belt and the limbs their furthest, so
  // the runner's box held and let go slowly (2 px/s per side) is where the
  // runner is, even in a frame that misses a foot: the zone the model must
  // not learn, whose bottom is the floor line where shadows fall.
  const float decay_px = 2.0F / config_.frame_rate_hz;
  const PixelBox& b = core_box_;
  if (!zone_valid_) {
    zone_ = {static_cast<float>(b.x0), static_cast<float>(b.y0), static_cast<float>(b.x1),
             static_cast<float>(b.y1)};
    zone_valid_ = true;
    return;
  }
  zone_.x0 = std::min(static_cast<float>(b.x0), zone_.x0 + decay_px);
  zone_.y0 = std::min(static_cast<float>(b.y0), zone_.y0 + decay_px);
  zone_.x1 = std::max(static_cast<float>(b.x1), zone_.x1 - decay_px);
  zone_.y1 = std::max(static_cast<float>(b.y1), zone_.y1 - decay_px);
}

PixelBox Segmenter::runner_zone() const {
  if (!zone_valid_) return runner_box_;
  return {static_cast<int>(std::floor(zone_.x0)), static_cast<int>(std::floor(zone_.y0)),
          static_cast<int>(std::ceil(zone_.x1)), static_cast<int>(std::ceil(zone_.y1))};
}

void Segmenter::select_runner(const PixelBox& search) {
  const BitMaskView clean = bits(clean_bits_), silhouette = bits(silhouette_bits_);
  std::fill(silhouette_bits_.begin(), silhouette_bits_.end(), 0U);
  const int count = labeller_.label(clean, true, search);
  const auto blobs = labeller_.blobs();
  int main = -1;
  for (int i = 0; i < count; ++i) {
    if (main < 0 || blobs[i].area_px > blobs[main].area_px) main = i;
  }
  runner_found_ = main >= 0 && blobs[main].area_px >= min_runner_area_px_;
  runner_area_px_ = 0;
  if (!runner_found_) {
    runner_box_ = core_box_ = {};
    return;
  }
  const Blob& runner = blobs[main];
  const int reach =
      static_cast<int>(config_.join_margin_fraction *
                       static_cast<float>(std::max(runner.box.width(), runner.box.height())));
  const PixelBox near = runner.box.grown(reach, reach);
  const float min_part = config_.min_part_area_fraction * static_cast<float>(runner.area_px);
  // A large part beyond the reach also joins where it meets the zone held
  // from earlier frames, and is bridged to the runner's blob (bridge_part).
  // It widens the zone (track_runner_zone follows core_box_) only once bridged.
  const bool hold_parts = zone_valid_ && config_.min_held_part_area_fraction > 0.0F;
  const PixelBox held = hold_parts ? runner_zone() : PixelBox{};
  const float min_held_part =
      config_.min_held_part_area_fraction * static_cast<float>(runner.area_px);
  int held_parts[kMaxBridgedParts];
  int held_count = 0;
  PixelBox box, core;
  for (int i = 0; i < count; ++i) {
    const auto area = static_cast<float>(blobs[i].area_px);
    const bool part = i == main || (area >= min_part && blobs[i].box.intersects(near));
    if (!part) {
      if (!hold_parts || area < min_held_part || !blobs[i].box.intersects(held) ||
          held_count == kMaxBridgedParts)
        continue;
      held_parts[held_count++] = i;
    }
    labeller_.select(i);
    box = box.united(blobs[i].box);
    runner_area_px_ += blobs[i].area_px;
    if (part) core = core.united(blobs[i].box);
  }
  labeller_.paint_selected(silhouette);
  runner_box_ = box;
  core_box_ = core;
  for (int k = 0; k < held_count; ++k) {
    if (bridge_part(main, held_parts[k])) core_box_ = core_box_.united(blobs[held_parts[k]].box);
  }
}

// Clothing between trunk and legs that matches the background leaves a gap
// the silhouette must not keep: the tracker fits a body, and a trunk and legs
// apart fit none (tune11-14: 1 of 2096 frames tracked). A held part above or
// below the runner's blob is joined to it column by column where both have
// pixels, across a gap of at most max_bridge_fraction of the zone's height,
// and each row of the bridge is filled from its leftmost to its rightmost
// pixel (loose shorts span the hips, the thighs leave them at the sides).
// True if anything was bridged.
bool Segmenter::bridge_part(int main, int part) {
  const BitMaskView silhouette = bits(silhouette_bits_);
  const auto runs = labeller_.runs();
  const auto extents = [&](int blob, std::vector<std::int16_t>& top,
                           std::vector<std::int16_t>& bottom) {
    std::fill(top.begin(), top.end(), std::int16_t{-1});
    std::fill(bottom.begin(), bottom.end(), std::int16_t{-1});
    for (const MaskRun& run : runs) {
      if (run.blob != blob) continue;
      for (int x = run.x0; x < run.x1; ++x) {
        const auto xi = static_cast<std::size_t>(x);
        if (top[xi] < 0) top[xi] = static_cast<std::int16_t>(run.y);  // runs come row by row
        bottom[xi] = static_cast<std::int16_t>(run.y);
      }
    }
  };
  extents(main, core_top_, core_bottom_);
  extents(part, part_top_, part_bottom_);
  const int max_gap =
      static_cast<int>(config_.max_bridge_fraction * static_cast<float>(runner_zone().height()));
  std::fill(bridge_left_.begin(), bridge_left_.end(), std::int16_t{-1});
  std::fill(bridge_right_.begin(), bridge_right_.end(), std::int16_t{-1});
  bool bridged = false;
  for (int x = 0; x < width_; ++x) {
    const auto xi = static_cast<std::size_t>(x);
    if (core_top_[xi] < 0 || part_top_[xi] < 0) continue;
    int from = 0, to = 0;  // the gap's rows [from, to)
    if (part_top_[xi] > core_bottom_[xi]) {
      from = core_bottom_[xi] + 1;
      to = part_top_[xi];
    } else if (part_bottom_[xi] < core_top_[xi]) {
      from = part_bottom_[xi] + 1;
      to = core_top_[xi];
    }
    if (to <= from || to - from > max_gap) continue;
    for (int y = from; y < to; ++y) {
      const auto yi = static_cast<std::size_t>(y);
      if (bridge_left_[yi] < 0) bridge_left_[yi] = static_cast<std::int16_t>(x);
      bridge_right_[yi] = static_cast<std::int16_t>(x);
    }
    bridged = true;
  }
  if (!bridged) return false;
  for (int y = 0; y < height_; ++y) {
    const auto yi = static_cast<std::size_t>(y);
    for (int x = bridge_left_[yi]; x >= 0 && x <= bridge_right_[yi]; ++x) {
      if (!silhouette.get(x, y)) ++runner_area_px_;
      silhouette.set(x, y, true);
    }
  }
  return true;
}

void Segmenter::fill_holes() {
  const BitMaskView silhouette = bits(silhouette_bits_);
  const int count = labeller_.label(silhouette, false, runner_box_);
  const auto holes = labeller_.blobs();
  const float max_hole = config_.max_hole_fraction * static_cast<float>(runner_area_px_);
  for (int i = 0; i < count; ++i) {
    // A clear blob that reaches the runner's box edge is outside, not a hole.
    if (holes[i].touches_edge || static_cast<float>(holes[i].area_px) > max_hole) continue;
    labeller_.select(i);
    runner_area_px_ += holes[i].area_px;
  }
  labeller_.paint_selected(silhouette);
}

// The silhouette as bytes, for the tracker and the outputs.
void Segmenter::unpack_silhouette() {
  const BitMaskView silhouette = bits(silhouette_bits_);
  // Only the rows the last frame drew into can be non-zero.
  for (int y = drawn_box_.y0; y < drawn_box_.y1; ++y) {
    std::memset(silhouette_.data() + std::ptrdiff_t{y} * width_ + drawn_box_.x0, 0,
                static_cast<std::size_t>(drawn_box_.width()));
  }
  drawn_box_ = {};
  if (!runner_found_) return;
  // Everything outside the runner's box is zero.
  const PixelBox around = runner_box_.clipped(frame_box_);
  for (int y = around.y0; y < around.y1; ++y) {
    unpack_mask_row_neon(silhouette.row(y), width_,
                         silhouette_.data() + std::ptrdiff_t{y} * width_);
  }
  drawn_box_ = {0, around.y0, width_, around.y1};  // whole rows were unpacked
}

void Segmenter::prepare_gate() {
  // Only last frame's zone around the runner can differ from "open".
  for (int y = gated_box_.y0; y < gated_box_.y1; ++y) {
    std::memset(gate_.data() + std::ptrdiff_t{y} * width_ + gated_box_.x0, kGateOpen,
                static_cast<std::size_t>(gated_box_.width()));
  }
  gated_box_ = {};
  shadow_rim_begin_ = shadow_row_begin_ = shadow_row_end_ = 0;
  if (!runner_found_) return;
  // Near the runner the model learns only what already looks like background...
  const int frozen_px = std::max(0, config_.frozen_margin_px);
  const PixelBox zone = runner_zone();
  const PixelBox frozen_box = zone.grown(frozen_px, frozen_px).clipped(frame_box_);
  const int near_px = frozen_px + std::max(0, config_.protect_margin_px);
  const PixelBox near = zone.grown(near_px, near_px).clipped(frame_box_);
  gated_box_ = near;
  for (int y = near.y0; y < near.y1; ++y) {
    std::memset(gate_.data() + std::ptrdiff_t{y} * width_ + near.x0, kGateIfBackground,
                static_cast<std::size_t>(near.width()));
  }
  // ...and nothing inside the runner's box: a pixel of the runner the model
  // happens to match must not teach it either, or a low-contrast runner
  // fades into the background. Global light changes still reach these
  // pixels through the brightness gain.
  for (int y = frozen_box.y0; y < frozen_box.y1; ++y) {
    std::memset(gate_.data() + std::ptrdiff_t{y} * width_ + frozen_box.x0, kGateFrozen,
                static_cast<std::size_t>(frozen_box.width()));
  }
  // Shadows fall on the belt: the shadow test runs in a band of rows at the
  // floor line, the bottom of the runner's zone (or everywhere, if so configured).
  if (config_.suppress_shadows) {
    const auto tall = static_cast<float>(zone.height());
    const int above = static_cast<int>(config_.shadow_band_above_fraction * tall);
    const int below = static_cast<int>(config_.shadow_band_below_fraction * tall);
    shadow_row_begin_ = config_.shadows_only_near_feet ? zone.y1 - above : 0;
    shadow_row_end_ = config_.shadows_only_near_feet ? zone.y1 + below : height_;
    const int rim = static_cast<int>(config_.shadow_rim_above_fraction * tall);
    shadow_rim_begin_ = config_.shadows_only_near_feet ? shadow_row_begin_ - rim : 0;
  }
}

}  // namespace stridecam
