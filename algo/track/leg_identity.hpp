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
};

class LegIdentityResolver {
 public:
  static constexpr int kMinOutlinePixels = 6;
  static constexpr float kDecisionEvidence = 2.0F;

  // `memory_s`: how long the evidence is remembered (the leaky sum's time
  // constant), in seconds of video at `fps`.
  Status configure(int width_px, int height_px, float fps, float memory_s);
  void reset();

  // Scores one registered frame; `luma` may be empty (no evidence then).
  OcclusionScore observe(PoseCost& cost, const BodyPose& pose, ConstGrayView luma);

  bool decided() const { return decided_; }
  // Until decided(), chain 0 (the model's right leg) is taken as the near leg.
  int near_chain() const { return near_chain_; }
  float evidence() const { return evidence_; }

  // The paper's continuity rule (section 2.5): true when exchanging the legs
  // of `pose` brings both closer to their predicted angles and velocities.
  static bool prefers_swap(const BodyPose& pose, const BodyPose& predicted);

 private:
  void outline_inside_other(int chain, ConstGrayView luma, OcclusionScore* score) const;

  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint64_t> leg_words_[2], interior_words_[2];
  BitMaskView leg_[2], interior_[2];
  RowRange rows_;
  float retention_ = 0.97F;  // per frame with a crossing
  float evidence_ = 0;
  bool decided_ = false;
  int near_chain_ = 0;
};

}  // namespace stridecam
