#include "algo/track/leg_identity.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>

namespace stridecam {
namespace {

// interior = mask pixels whose 4 neighbours are all in the mask.
void erode4(const BitMaskView& mask, const BitMaskView& out, RowRange rows) {
  for (int y = rows.first; y < rows.last; ++y) {
    const std::uint64_t* row = mask.row(y);
    const std::uint64_t* up = y > 0 ? mask.row(y - 1) : nullptr;
    const std::uint64_t* down = y + 1 < mask.height ? mask.row(y + 1) : nullptr;
    std::uint64_t* dst = out.row(y);
    for (int w = 0; w < mask.words_per_row; ++w) {
      const std::uint64_t m = row[w];
      const std::uint64_t left = (m << 1) | (w > 0 ? row[w - 1] >> 63 : 0);
      const std::uint64_t right = (m >> 1) | (w + 1 < mask.words_per_row ? row[w + 1] << 63 : 0);
      dst[w] = m & left & right & (up ? up[w] : 0) & (down ? down[w] : 0);
    }
  }
}

int gradient_at(ConstGrayView luma, int x, int y) {
  if (x < 1 || y < 1 || x + 1 >= luma.width || y + 1 >= luma.height) return 0;
  return std::abs(int{luma.at(x + 1, y)} - int{luma.at(x - 1, y)}) +
         std::abs(int{luma.at(x, y + 1)} - int{luma.at(x, y - 1)});
}

}  // namespace

Status LegIdentityResolver::configure(int width_px, int height_px, float fps, float memory_s,
                                      float shading_weight) {
  if (!(fps > 0.0F) || !(memory_s > 0.0F)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "leg identity needs a frame rate and a memory above 0 (got %g fps, %g s)",
                         static_cast<double>(fps), static_cast<double>(memory_s));
  }
  retention_ = std::exp(-1.0F / (fps * memory_s));
  shading_weight_ = shading_weight;
  width_ = width_px;
  height_ = height_px;
  const std::size_t words = BitMaskView::words_for(width_px, height_px);
  for (int c = 0; c < 2; ++c) {
    leg_words_[c].assign(words, 0);
    interior_words_[c].assign(words, 0);
    leg_[c] = BitMaskView::over(leg_words_[c], width_px, height_px);
    interior_[c] = BitMaskView::over(interior_words_[c], width_px, height_px);
  }
  part_words_.assign(words, 0);
  part_ = BitMaskView::over(part_words_, width_px, height_px);
  reset();
  return Status::ok();
}

void LegIdentityResolver::reset() {
  evidence_ = 0;
  last_vote_ = 0;
  decided_ = false;
  near_chain_ = 0;
}

void LegIdentityResolver::outline_inside_other(int chain, ConstGrayView luma,
                                               OcclusionScore* score) const {
  const BitMaskView& mine = leg_[chain];
  const BitMaskView& my_interior = interior_[chain];
  const BitMaskView& other_interior = interior_[1 - chain];
  long sum = 0;
  int count = 0;
  for (int y = rows_.first; y < rows_.last; ++y) {
    for (int w = 0; w < mine.words_per_row; ++w) {
      std::uint64_t bits = mine.row(y)[w] & ~my_interior.row(y)[w] & other_interior.row(y)[w];
      while (bits != 0) {
        const int x = w * 64 + std::countr_zero(bits);
        bits &= bits - 1;
        sum += gradient_at(luma, x, y);
        ++count;
      }
    }
  }
  score->pixels[chain] = count;
  score->mean_gradient[chain] = count > 0 ? static_cast<float>(sum) / static_cast<float>(count) : 0;
}

float LegIdentityResolver::mean_luma_outside(const BitMaskView& part, const BitMaskView& other,
                                             RowRange rows, ConstGrayView luma) const {
  long sum = 0;
  int count = 0;
  for (int y = rows.first; y < rows.last; ++y) {
    for (int w = 0; w < part.words_per_row; ++w) {
      std::uint64_t bits = part.row(y)[w] & ~other.row(y)[w];
      while (bits != 0) {
        const int x = w * 64 + std::countr_zero(bits);
        bits &= bits - 1;
        sum += luma.at(x, y);
        ++count;
      }
    }
  }
  return count >= kMinShadingPixels ? static_cast<float>(sum) / static_cast<float>(count) : 0.0F;
}

void LegIdentityResolver::shading(PoseCost& cost, const BodyPose& pose, ConstGrayView luma,
                                  OcclusionScore* score) {
  const BitMaskView& sil = cost.silhouette_bits();
  float evidence = 0;
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 2; ++k) {  // thigh, shank
      const BodySegment segment[1] = {kLegChain[c][k]};
      RowRange rows;
      cost.draw_segments(pose, segment, part_, &rows);
      for (int y = rows.first; y < rows.last; ++y) {
        for (int w = 0; w < part_.words_per_row; ++w)
          part_.row(y)[w] &= sil.row(y)[w];
      }
      (k == 0 ? score->thigh_luma : score->shank_luma)[c] =
          mean_luma_outside(part_, leg_[1 - c], rows, luma);
    }
  }
  for (const float* m : {score->thigh_luma, score->shank_luma}) {
    if (m[0] > 0 && m[1] > 0) evidence += (m[0] - m[1]) / (m[0] + m[1] + 8.0F);
  }
  score->shading = evidence;
}

bool LegIdentityResolver::legs_together(const BodyPose& pose) {
  const auto apart = [&](int k) {
    return std::fabs(pose.rotation_rad[index_of(kLegChain[0][k])] -
                     pose.rotation_rad[index_of(kLegChain[1][k])]);
  };
  return apart(0) < kTogetherThighRad && apart(1) < kTogetherShankRad;
}

OcclusionScore LegIdentityResolver::observe(PoseCost& cost, const BodyPose& pose,
                                            ConstGrayView luma) {
  OcclusionScore score;
  last_vote_ = 0;
  if (luma.empty() || !luma.same_size(width_, height_)) return score;
  if (legs_together(pose)) evidence_ = std::clamp(evidence_, -kTogetherEvidence, kTogetherEvidence);
  RowRange drawn[2];
  for (int c = 0; c < 2; ++c) {
    const BodySegment leg[2] = {kLegChain[c][0], kLegChain[c][1]};
    cost.draw_segments(pose, leg, leg_[c], &drawn[c]);
    // The far leg is only seen where the silhouette is.
    const BitMaskView& sil = cost.silhouette_bits();
    for (int y = drawn[c].first; y < drawn[c].last; ++y) {
      for (int w = 0; w < leg_[c].words_per_row; ++w)
        leg_[c].row(y)[w] &= sil.row(y)[w];
    }
  }
  rows_ = drawn[0];
  rows_.include(drawn[1].first, drawn[1].last);
  if (rows_.empty()) return score;
  // erode4 writes every word of rows_, the only rows read below.
  for (int c = 0; c < 2; ++c)
    erode4(leg_[c], interior_[c], rows_);
  outline_inside_other(0, luma, &score);
  outline_inside_other(1, luma, &score);
  if (shading_weight_ > 0.0F) shading(cost, pose, luma, &score);
  const bool edges_seen =
      score.pixels[0] >= kMinOutlinePixels && score.pixels[1] >= kMinOutlinePixels;
  if (edges_seen || score.shading != 0.0F) {
    const float a = score.mean_gradient[0];
    const float b = score.mean_gradient[1];
    const float edges = edges_seen ? (a - b) / (a + b + 4.0F) : 0.0F;
    // A leaky sum: old evidence fades, so if the optimiser ever exchanges
    // the two chains, the evidence after it turns the decision over.
    last_vote_ = edges + shading_weight_ * score.shading;
    evidence_ = retention_ * evidence_ + last_vote_;
    if (evidence_ >= kDecisionEvidence) {
      decided_ = true;
      near_chain_ = 0;
    } else if (evidence_ <= -kDecisionEvidence) {
      decided_ = true;
      near_chain_ = 1;
    }
  }
  return score;
}

bool LegIdentityResolver::prefers_swap(const BodyPose& pose, const BodyPose& predicted) {
  float keep = 0;
  float swap = 0;
  for (int k = 0; k < 3; ++k) {
    const int r = index_of(kLegChain[0][k]);
    const int l = index_of(kLegChain[1][k]);
    const float dr = pose.rotation_rad[r] - predicted.rotation_rad[r];
    const float dl = pose.rotation_rad[l] - predicted.rotation_rad[l];
    const float sr = pose.rotation_rad[r] - predicted.rotation_rad[l];
    const float sl = pose.rotation_rad[l] - predicted.rotation_rad[r];
    keep += dr * dr + dl * dl;
    swap += sr * sr + sl * sl;
  }
  // Hysteresis: swapping must be clearly better (a crossing makes both equal).
  return swap * 2.0F < keep;
}

}  // namespace stridecam
