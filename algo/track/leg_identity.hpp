// Which tracked leg is the near one. A side silhouette cannot tell the legs
// apart; the image can: where the legs cross, the near leg's outline runs
// through the middle of the silhouette as a real luma edge (it occludes the
// far leg), while the far leg's outline there is hidden behind the near leg.
// Each frame with a crossing scores both legs' outlines inside the other leg
// against the luma gradient; a leaky sum decides once it is clear and keeps
// checking (continuity keeps the chains apart between crossings).
#pragma once

#include <cstdint>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/image/bit_mask.hpp"
#include "algo/track/body_pose.hpp"
#include "algo/track/pose_cost.hpp"

namespace stridecam {

struct OcclusionScore {
  float mean_gradient[2] = {0, 0};  // per leg chain, over its outline inside the other leg
  int pixels[2] = {0, 0};
  // Shading: the far leg is further from the light and in the near one's
  // shadow. Per chain, the mean luma of its thigh and of its shank where the
  // other leg is not drawn (0 where too few pixels are seen).
  float thigh_luma[2] = {0, 0};
  float shank_luma[2] = {0, 0};
  float shading = 0;  // this frame's shading evidence, > 0: chain 0 is the brighter
};

class LegIdentityResolver {
 public:
  static constexpr int kMinOutlinePixels = 6;
  static constexpr float kDecisionEvidence = 2.0F;
  static constexpr int kMinShadingPixels = 24;
  // Legs together: both chains' thighs within kTogetherThighRad and shanks
  // within kTogetherShankRad of each other. Only there can the optimiser
  // exchange the chains (both drawn on one leg, then parting), so there the
  // evidence is held within +-kTogetherEvidence: what follows decides anew.
  static constexpr float kTogetherThighRad = 0.21F;  // 12 degrees
  static constexpr float kTogetherShankRad = 0.26F;  // 15 degrees
  static constexpr float kTogetherEvidence = 2.5F;

  // `memory_s`: how long the evidence is remembered (the leaky sum's time
  // constant), in seconds of video at `fps`.
  // `shading_weight`: the shading evidence's weight beside the occlusion
  // edges' (0: edges alone).
  Status configure(int width_px, int height_px, float fps, float memory_s,
                   float shading_weight = 0.0F);
  void reset();

  // Scores one registered frame; `luma` may be empty (no evidence then).
  OcclusionScore observe(PoseCost& cost, const BodyPose& pose, ConstGrayView luma);

  bool decided() const { return decided_; }
  // Until decided(), chain 0 (the model's right leg) is taken as the near leg.
  int near_chain() const { return near_chain_; }
  float evidence() const { return evidence_; }
  // The last observed frame's own vote (edges plus weighted shading; > 0:
  // chain 0 is the near leg, 0: no evidence that frame).
  float last_vote() const { return last_vote_; }

  static bool legs_together(const BodyPose& pose);

  // The paper's continuity rule (section 2.5): true when exchanging the legs
  // of `pose` brings both closer to their predicted angles and velocities.
  static bool prefers_swap(const BodyPose& pose, const BodyPose& predicted);

 private:
  void outline_inside_other(int chain, ConstGrayView luma, OcclusionScore* score) const;
  void shading(PoseCost& cost, const BodyPose& pose, ConstGrayView luma, OcclusionScore* score);
  // Mean luma where `part` is set and `other` is not (0 below kMinShadingPixels).
  float mean_luma_outside(const BitMaskView& part, const BitMaskView& other, RowRange rows,
                          ConstGrayView luma) const;

  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint64_t> leg_words_[2], interior_words_[2], part_words_;
  BitMaskView leg_[2], interior_[2], part_;
  float shading_weight_ = 0;
  RowRange rows_;
  float retention_ = 0.97F;  // per frame with a crossing
  float evidence_ = 0;
  float last_vote_ = 0;
  bool decided_ = false;
  int near_chain_ = 0;
};

}  // namespace stridecam
