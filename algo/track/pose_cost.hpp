// The registration cost of the paper's equation 3, |m - d|: the number of
// pixels where the posed model and the observed silhouette disagree, counted
// bit-packed (XOR + popcount, 128 pixels per NEON instruction pair). A staged
// search evaluates one leg at a time: the rest of the body is drawn once into
// a base mask and only the moving leg is drawn per evaluation; per-row base
// counts make the result the exact whole-image mismatch anyway.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algo/body/body_model.hpp"
#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/image/bit_mask.hpp"
#include "algo/track/body_pose.hpp"
#include "algo/track/polygon_raster.hpp"

namespace stridecam {

// The three segments of one leg, proximal first. Chain 0 = the model's right leg.
inline constexpr BodySegment kLegChain[2][3] = {
    {BodySegment::kRightThigh, BodySegment::kRightShank, BodySegment::kRightFoot},
    {BodySegment::kLeftThigh, BodySegment::kLeftShank, BodySegment::kLeftFoot}};

// Pixels of the silhouette, of the posed model and of both, in some rows.
struct Overlap {
  std::uint32_t silhouette_px = 0;
  std::uint32_t model_px = 0;
  std::uint32_t shared_px = 0;
  std::uint32_t mismatch_px() const { return silhouette_px + model_px - 2 * shared_px; }
  Overlap operator+(const Overlap& o) const {
    return {silhouette_px + o.silhouette_px, model_px + o.model_px, shared_px + o.shared_px};
  }
  // Intersection over union; 0 when both are empty.
  float iou() const {
    const std::uint32_t either = silhouette_px + model_px - shared_px;
    return either > 0 ? static_cast<float>(shared_px) / static_cast<float>(either) : 0.0F;
  }
};

struct SilhouetteStats {
  std::uint32_t area_px = 0;
  RowRange rows;
  int x_first = 0;  // inclusive column bounds of the silhouette
  int x_last = -1;
  float centroid_x = 0;
  float centroid_y = 0;
};

class PoseCost {
 public:
  // Sizes every buffer; the only place this class allocates.
  Status configure(int width_px, int height_px);

  // The observed silhouette (0 = background, else runner), at the configured size.
  void set_silhouette(ConstGrayView mask);
  // The same, already bit-packed (the segmenter's silhouette_bits).
  void set_silhouette_bits(const BitMaskView& bits);
  const SilhouetteStats& silhouette_stats() const { return stats_; }
  const BitMaskView& silhouette_bits() const { return silhouette_; }

  void set_model(const BodyModel& model);
  const BodyModel& model() const { return model_; }
  Point2f trunk_pivot() const { return trunk_pivot_; }

  // The floor: model pixels in rows below `row` cost `weight` extra each (a
  // foot cannot go through the belt, even where the silhouette lost the
  // shoe). A negative row or weight 0: no floor.
  void set_floor(int row, std::uint32_t weight) {
    if (row != floor_row_ || weight != floor_weight_) last_full_valid_ = false;
    floor_row_ = row;
    floor_weight_ = weight;
  }

  // Whole-body mismatch (every segment drawn per call), plus the floor's cost.
  // The same pose again, with nothing drawn or changed in between, returns
  // the last result without drawing (the drawing it left is that pose's).
  std::uint32_t full_mismatch(const BodyPose& pose);

  // Silhouette pixels the pose drawn by the last full_mismatch() leaves
  // uncovered in rows [first_row, height): a leg the search has lost.
  std::uint32_t uncovered_from_row(int first_row) const;
  // The silhouette and the pose drawn by the last full_mismatch() in rows
  // [first_row, last_row) (no floor cost).
  Overlap overlap_in_rows(int first_row, int last_row) const;

  // Leg stage: draws everything except leg `chain` (from its segment
  // `first_moving` on: 0 the whole leg, 2 the foot alone) at `pose` into the
  // base once; leg_mismatch() then draws only those segments (with the
  // pose's other parameters unchanged from begin_leg_stage()).
  void begin_leg_stage(const BodyPose& pose, int chain, int first_moving = 0);
  std::uint32_t leg_mismatch(const BodyPose& pose);
  // Pixels the leg drawn by the last leg_mismatch() shares with the other leg.
  std::uint32_t leg_overlap() const;

  // Draws the given segments of a pose into `out` (cleared first); for the
  // left/right resolver and tests.
  void draw_segments(const BodyPose& pose, std::span<const BodySegment> segments,
                     const BitMaskView& out, RowRange* drawn);
  int width_px() const { return width_; }
  int height_px() const { return height_; }

 private:
  void update_stats();
  // Set bits of `mask` in the rows of `drawn` below the floor, times the weight.
  std::uint32_t below_floor_cost(const BitMaskView& mask, RowRange drawn) const;
  // Mismatch of base vs silhouette in a window (from the summed-area table).
  std::uint32_t base_area_mismatch(RowRange rows, WordWindow words) const;

  int width_ = 0;
  int height_ = 0;
  BodyModel model_;
  Point2f trunk_pivot_;
  std::vector<std::uint64_t> silhouette_words_, base_words_, moving_words_, other_leg_words_;
  BitMaskView silhouette_, base_, moving_, other_leg_;
  RowRange other_drawn_;
  // Mismatch of base vs silhouette in rows [0, y) and 128-bit vectors [0, v)
  // of each row, at y * (vectors per row + 1) + v: a summed-area table, so
  // any window of it costs four reads.
  std::vector<std::uint32_t> base_area_;
  int area_stride_ = 0;
  RowRange base_drawn_;
  RowRange moving_drawn_;
  ColumnRange moving_columns_;  // holds every bit set in moving_
  int leg_chain_ = 0;
  int first_moving_ = 0;
  Rigid2 leg_parent_;  // the moving leg's parent (pelvis) transform in this leg stage
  int floor_row_ = -1;
  std::uint32_t floor_weight_ = 0;
  std::uint32_t base_below_floor_ = 0;
  SilhouetteStats stats_;
  BodyPose last_full_pose_;
  std::uint32_t last_full_mismatch_ = 0;
  bool last_full_valid_ = false;
};

}  // namespace stridecam
