#include "algo/pipeline/stance_foot_keep_out.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace stridecam {
namespace {

constexpr float kFootReachMargin = 1.25F;

struct FootLandmarks {
  Landmark ankle, heel, toe;
};
constexpr std::array<FootLandmarks, 2> kFeet{{
    {Landmark::kRightAnkle, Landmark::kRightHeel, Landmark::kRightToe},
    {Landmark::kLeftAnkle, Landmark::kLeftHeel, Landmark::kLeftToe},
}};
static_assert(kFeet.size() <= Segmenter::kMaxKeepOut, "the segmenter keeps a disc for each foot");

float foot_reach_px(const BodyModel& model, const FootLandmarks& foot) {
  const Point2f a = landmark(model, foot.ankle);
  const auto distance = [&](Landmark l) {
    const Point2f p = landmark(model, l);
    return std::hypot(p.x - a.x, p.y - a.y);
  };
  return kFootReachMargin * std::max(distance(foot.heel), distance(foot.toe));
}

}  // namespace

void StanceFootKeepOut::update(const PoseEstimate* pose, const BodyModel& model,
                               Segmenter& segmenter) {
  if (!pose) {
    have_previous_ = false;
    segmenter.set_noise_keep_out({});
    return;
  }
  const float forwards = model.facing == Facing::kRight ? 1.0F : -1.0F;
  std::array<BlockNoise::KeepOut, kFeet.size()> discs{};
  std::size_t count = 0;
  for (std::size_t k = 0; k < kFeet.size(); ++k) {
    const Point2f ankle = pose->landmarks[index_of(kFeet[k].ankle)];
    if (have_previous_ && (ankle.x - previous_ankle_x_[k]) * forwards < 0.0F)
      discs[count++] = {ankle.x, ankle.y, foot_reach_px(model, kFeet[k])};
    previous_ankle_x_[k] = ankle.x;
  }
  have_previous_ = true;
  segmenter.set_noise_keep_out(std::span(discs.data(), count));
}

}  // namespace stridecam
