#include "algo/track/pose_cost.hpp"

#include <algorithm>
#include <bit>

#include "algo/core/check.hpp"
#include "algo/image/mismatch_count.hpp"
#include "algo/track/union_mismatch.hpp"

namespace stridecam {

Status PoseCost::configure(int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px > 4096 || height_px > 4096) {
    return Status::error(StatusCode::kInvalidArgument, "tracking size %dx%d is out of range",
                         width_px, height_px);
  }
  width_ = width_px;
  height_ = height_px;
  const std::size_t words = BitMaskView::words_for(width_px, height_px);
  silhouette_words_.assign(words, 0);
  base_words_.assign(words, 0);
  moving_words_.assign(words, 0);
  other_leg_words_.assign(words, 0);
  other_leg_ = BitMaskView::over(other_leg_words_, width_px, height_px);
  other_drawn_ = {};
  silhouette_ = BitMaskView::over(silhouette_words_, width_px, height_px);
  base_ = BitMaskView::over(base_words_, width_px, height_px);
  moving_ = BitMaskView::over(moving_words_, width_px, height_px);
  area_stride_ = base_.words_per_row / 2 + 1;
  base_area_.assign(static_cast<std::size_t>(height_px + 1) * area_stride_, 0);
  base_drawn_ = {};
  moving_drawn_ = {};
  moving_columns_ = {};
  last_full_valid_ = false;
  return Status::ok();
}

void PoseCost::set_silhouette(ConstGrayView mask) {
  STRIDECAM_CHECK(mask.same_size(width_, height_));
  pack_mask(mask, silhouette_);
  last_full_valid_ = false;
  update_stats();
}

void PoseCost::set_silhouette_bits(const BitMaskView& bits) {
  STRIDECAM_CHECK(bits.width == width_ && bits.height == height_);
  STRIDECAM_CHECK(bits.words_per_row == silhouette_.words_per_row);
  std::copy(bits.words, bits.words + bits.word_count(), silhouette_.words);
  last_full_valid_ = false;
  update_stats();
}

void PoseCost::update_stats() {
  // Masks of the bit positions whose index has bit j set: the sum of the
  // indices of a word's set bits is sum_j 2^j popcount(word & kIndexBit[j]).
  static constexpr std::uint64_t kIndexBit[6] = {0xAAAAAAAAAAAAAAAAULL, 0xCCCCCCCCCCCCCCCCULL,
                                                 0xF0F0F0F0F0F0F0F0ULL, 0xFF00FF00FF00FF00ULL,
                                                 0xFFFF0000FFFF0000ULL, 0xFFFFFFFF00000000ULL};
  SilhouetteStats s;
  s.x_first = width_;
  std::uint64_t sum_x = 0;
  std::uint64_t sum_y = 0;
  for (int y = 0; y < height_; ++y) {
    const std::uint64_t* row = silhouette_.row(y);
    std::uint32_t row_count = 0;
    for (int w = 0; w < silhouette_.words_per_row; ++w) {
      const std::uint64_t word = row[w];
      if (word == 0) continue;
      const auto n = static_cast<std::uint32_t>(std::popcount(word));
      row_count += n;
      std::uint64_t index_sum = static_cast<std::uint64_t>(w) * 64U * n;
      for (int j = 0; j < 6; ++j) {
        index_sum += static_cast<std::uint64_t>(std::popcount(word & kIndexBit[j])) << j;
      }
      sum_x += index_sum;
      const int first = w * 64 + std::countr_zero(word);
      const int last = w * 64 + 63 - std::countl_zero(word);
      if (first < s.x_first) s.x_first = first;
      if (last > s.x_last) s.x_last = last;
    }
    if (row_count == 0) continue;
    s.rows.include(y, y + 1);
    s.area_px += row_count;
    sum_y += static_cast<std::uint64_t>(row_count) * static_cast<std::uint64_t>(y);
  }
  if (s.area_px > 0) {
    s.centroid_x = static_cast<float>(static_cast<double>(sum_x) / s.area_px) + 0.5F;
    s.centroid_y = static_cast<float>(static_cast<double>(sum_y) / s.area_px) + 0.5F;
  }
  stats_ = s;
}

void PoseCost::set_model(const BodyModel& model) {
  model_ = model;
  trunk_pivot_ = trunk_centroid(model);
  last_full_valid_ = false;
}

std::uint32_t PoseCost::full_mismatch(const BodyPose& pose) {
  if (last_full_valid_ && same_pose(pose, last_full_pose_)) return last_full_mismatch_;
  const SegmentTransforms t = segment_transforms(model_, trunk_pivot_, pose);
  const PolygonRasterizer raster;
  clear_rows(moving_, moving_drawn_, moving_columns_);
  moving_drawn_ = {};
  moving_columns_ = {};
  for (int i = 0; i < kBodySegmentCount; ++i) {
    raster.draw_segment(model_.shapes[i], t[i], moving_, &moving_drawn_, &moving_columns_);
  }
  // Outside the rows and columns of both, model and silhouette are empty.
  RowRange rows = moving_drawn_;
  rows.include(stats_.rows.first, stats_.rows.last);
  ColumnRange columns = moving_columns_;
  columns.include(stats_.x_first, stats_.x_last + 1);
  if (rows.empty()) return 0;
  const WordWindow w = vector_words(columns);
  const auto mismatch = static_cast<std::uint32_t>(mismatch_count_window(
      moving_.row(rows.first) + w.first, silhouette_.row(rows.first) + w.first,
      static_cast<std::size_t>(moving_.words_per_row),
      static_cast<std::size_t>(rows.last - rows.first), static_cast<std::size_t>(w.words())));
  last_full_pose_ = pose;
  last_full_mismatch_ = mismatch + below_floor_cost(moving_, moving_drawn_);
  last_full_valid_ = true;
  return last_full_mismatch_;
}

std::uint32_t PoseCost::below_floor_cost(const BitMaskView& mask, RowRange drawn) const {
  if (floor_weight_ == 0 || floor_row_ < 0 || drawn.empty()) return 0;
  std::uint32_t count = 0;
  for (int y = drawn.first > floor_row_ + 1 ? drawn.first : floor_row_ + 1; y < drawn.last; ++y) {
    const std::uint64_t* m = mask.row(y);
    for (int w = 0; w < mask.words_per_row; ++w)
      count += static_cast<std::uint32_t>(std::popcount(m[w]));
  }
  return count * floor_weight_;
}

std::uint32_t PoseCost::uncovered_from_row(int first_row) const {
  std::uint32_t count = 0;
  for (int y = first_row < 0 ? 0 : first_row; y < height_; ++y) {
    const std::uint64_t* s = silhouette_.row(y);
    const std::uint64_t* m = moving_.row(y);
    for (int w = 0; w < silhouette_.words_per_row; ++w) {
      count += static_cast<std::uint32_t>(std::popcount(s[w] & ~m[w]));
    }
  }
  return count;
}

Overlap PoseCost::overlap_in_rows(int first_row, int last_row) const {
  // Only rows holding silhouette or model pixels count anything.
  RowRange rows = moving_drawn_;
  rows.include(stats_.rows.first, stats_.rows.last);
  const int first = std::max({first_row, rows.first, 0});
  const int last = std::min({last_row, rows.last, height_});
  Overlap o;
  if (first >= last) return o;
  const std::size_t words =
      static_cast<std::size_t>(last - first) * static_cast<std::size_t>(silhouette_.words_per_row);
  const std::uint64_t* s = silhouette_.row(first);
  const std::uint64_t* m = moving_.row(first);
  o.silhouette_px = static_cast<std::uint32_t>(overlap_count(s, s, words));
  o.model_px = static_cast<std::uint32_t>(overlap_count(m, m, words));
  o.shared_px = static_cast<std::uint32_t>(overlap_count(s, m, words));
  return o;
}

void PoseCost::begin_leg_stage(const BodyPose& pose, int chain, int first_moving) {
  STRIDECAM_CHECK(chain == 0 || chain == 1);
  STRIDECAM_CHECK(first_moving >= 0 && first_moving < 3);
  leg_chain_ = chain;
  first_moving_ = first_moving;
  last_full_valid_ = false;  // moving_ is the leg's from here
  const SegmentTransforms t = segment_transforms(model_, trunk_pivot_, pose);
  leg_parent_ = t[static_cast<std::size_t>(parent_segment(kLegChain[chain][0]))];
  const PolygonRasterizer raster;
  clear_rows(base_, base_drawn_);
  base_drawn_ = {};
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const auto s = static_cast<BodySegment>(i);
    bool moving = false;
    for (int k = first_moving; k < 3; ++k)
      moving = moving || s == kLegChain[chain][k];
    if (moving) continue;
    raster.draw_segment(model_.shapes[i], t[i], base_, &base_drawn_);
  }
  clear_rows(other_leg_, other_drawn_);
  other_drawn_ = {};
  for (const BodySegment s : kLegChain[1 - chain]) {
    raster.draw_segment(model_.shapes[index_of(s)], t[index_of(s)], other_leg_, &other_drawn_);
  }
  base_below_floor_ = below_floor_cost(base_, base_drawn_);
  const int vectors = area_stride_ - 1;
  std::uint32_t* area = base_area_.data();  // row 0 and column 0 stay 0
  for (int y = 0; y < height_; ++y) {
    const std::uint64_t* b = base_.row(y);
    const std::uint64_t* s = silhouette_.row(y);
    const std::uint32_t* above = area + static_cast<std::ptrdiff_t>(y) * area_stride_;
    std::uint32_t* here = area + static_cast<std::ptrdiff_t>(y + 1) * area_stride_;
    std::uint32_t run = 0;
    for (int v = 0; v < vectors; ++v) {
      run += static_cast<std::uint32_t>(std::popcount(b[2 * v] ^ s[2 * v]) +
                                        std::popcount(b[2 * v + 1] ^ s[2 * v + 1]));
      here[v + 1] = above[v + 1] + run;
    }
  }
}

std::uint32_t PoseCost::base_area_mismatch(RowRange rows, WordWindow words) const {
  const auto at = [&](int y, int word) {
    return base_area_[static_cast<std::size_t>(y) * area_stride_ + word / 2];
  };
  return at(rows.last, words.last) - at(rows.first, words.last) - at(rows.last, words.first) +
         at(rows.first, words.first);
}

std::uint32_t PoseCost::leg_mismatch(const BodyPose& pose) {
  Rigid2 t[3];
  chain_transforms(model_, leg_parent_, pose, kLegChain[leg_chain_], t);
  const PolygonRasterizer raster;
  last_full_valid_ = false;
  clear_rows(moving_, moving_drawn_, moving_columns_);
  moving_drawn_ = {};
  moving_columns_ = {};
  for (int k = first_moving_; k < 3; ++k) {
    raster.draw_segment(model_.shapes[index_of(kLegChain[leg_chain_][k])], t[k], moving_,
                        &moving_drawn_, &moving_columns_);
  }
  const std::uint32_t total =
      base_area_mismatch({0, height_}, {0, 2 * (area_stride_ - 1)}) + base_below_floor_;
  if (moving_drawn_.empty()) return total;
  // Outside the leg's rows and columns the body is the base alone.
  const RowRange r = moving_drawn_;
  const WordWindow w = vector_words(moving_columns_);
  const auto inside = static_cast<std::uint32_t>(union_mismatch_count_window(
      base_.row(r.first) + w.first, moving_.row(r.first) + w.first,
      silhouette_.row(r.first) + w.first, static_cast<std::size_t>(moving_.words_per_row),
      static_cast<std::size_t>(r.last - r.first), static_cast<std::size_t>(w.words())));
  return total - base_area_mismatch(r, w) + inside + below_floor_cost(moving_, r);
}

std::uint32_t PoseCost::leg_overlap() const {
  RowRange r = moving_drawn_;
  if (r.empty() || other_drawn_.empty()) return 0;
  if (other_drawn_.first > r.first) r.first = other_drawn_.first;
  if (other_drawn_.last < r.last) r.last = other_drawn_.last;
  if (r.empty()) return 0;
  const std::size_t words =
      static_cast<std::size_t>(r.last - r.first) * static_cast<std::size_t>(moving_.words_per_row);
  return static_cast<std::uint32_t>(
      overlap_count(moving_.row(r.first), other_leg_.row(r.first), words));
}

void PoseCost::draw_segments(const BodyPose& pose, std::span<const BodySegment> segments,
                             const BitMaskView& out, RowRange* drawn) {
  const SegmentTransforms t = segment_transforms(model_, trunk_pivot_, pose);
  const PolygonRasterizer raster;
  clear_rows(out, {0, out.height});  // a word loop: no memset (see clear_rows)
  *drawn = {};
  for (const BodySegment s : segments) {
    raster.draw_segment(model_.shapes[index_of(s)], t[index_of(s)], out, drawn);
  }
}

}  // namespace stridecam
