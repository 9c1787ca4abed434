// The frame's fit quality: 1 where the posed model and the silhouette agree
// everywhere, lower as the pose or the silhouette departs from the other; a
// frame below TrackerConfig::min_fit is not output but still tracked from.
#include "algo/track/fit_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algo/body/proportional_model.hpp"
#include "algo/track/tracker.hpp"
#include "tests/algo/track/track_test_scene.hpp"

namespace stridecam {
namespace {

using namespace track_test;  // NOLINT(google-build-using-namespace)

BodyModel model() {
  return test_model();
}

BodyPose stride_pose(float phase) {
  const float w = 2 * 3.14159265F * phase;
  BodyPose p;
  p.rotation_rad[index_of(BodySegment::kTrunk)] = 8 * kRad;
  for (int side = 0; side < 2; ++side) {
    const float ws = w + static_cast<float>(side) * 3.14159265F;
    const float thigh = 10 + 30 * std::sin(ws);
    const float knee = 45 - 40 * std::cos(ws - 0.5F);
    p.rotation_rad[index_of(kLegChain[side][0])] = -thigh * kRad;
    p.rotation_rad[index_of(kLegChain[side][1])] = -(thigh - knee) * kRad;
    p.rotation_rad[index_of(kLegChain[side][2])] = -(thigh - knee + 5) * kRad;
  }
  return p;
}

// Silhouettes drawn from the model itself.
class Scene {
 public:
  Scene() : bytes_(kWidth * kHeight, 0), words_(BitMaskView::words_for(kWidth, kHeight), 0) {
    EXPECT_TRUE(cost_.configure(kWidth, kHeight).is_ok());
    cost_.set_model(model());
    bits_ = BitMaskView::over(words_, kWidth, kHeight);
  }
  GrayView render(const BodyPose& pose) {
    RowRange rows;
    cost_.draw_segments(pose, kAll, bits_, &rows);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        bytes_[y * kWidth + x] = bits_.get(x, y) ? 255 : 0;
    return {bytes_.data(), kWidth, kHeight, kWidth};
  }
  PoseCost& cost() { return cost_; }
  // fit_quality of `pose` on `silhouette`, as the tracker measures it.
  float fit(ConstGrayView silhouette, const BodyPose& pose) {
    cost_.set_silhouette(silhouette);
    cost_.full_mismatch(pose);
    const SegmentTransforms t = segment_transforms(cost_.model(), cost_.trunk_pivot(), pose);
    const int hip_row = static_cast<int>(
        t[index_of(BodySegment::kPelvis)].apply(landmark(cost_.model(), Landmark::kRightHip)).y);
    return fit_quality(cost_.overlap_in_rows(0, kHeight), cost_.overlap_in_rows(hip_row, kHeight));
  }

 private:
  PoseCost cost_;
  std::vector<std::uint8_t> bytes_;
  std::vector<std::uint64_t> words_;
  BitMaskView bits_;
};

TEST(FitQuality, IsOneForTheModelDrawnOnItsOwnSilhouette) {
  Scene scene;
  for (float phase : {0.0F, 0.3F, 0.7F}) {
    const BodyPose pose = stride_pose(phase);
    EXPECT_EQ(scene.fit(scene.render(pose), pose), 1.0F) << phase;
  }
}

// The counts are the cost's own: their mismatch is full_mismatch() (no
// floor set), and rows split anywhere add up to the whole.
TEST(FitQuality, TheOverlapCountsAreTheCostsOwnAndAddUp) {
  Scene scene;
  const GrayView silhouette = scene.render(stride_pose(0.3F));
  BodyPose moved = stride_pose(0.35F);
  moved.tx_px += 3;
  PoseCost& cost = scene.cost();
  cost.set_silhouette(silhouette);
  const std::uint32_t mismatch = cost.full_mismatch(moved);
  const Overlap whole = cost.overlap_in_rows(0, kHeight);
  EXPECT_EQ(whole.mismatch_px(), mismatch);
  EXPECT_EQ(whole.silhouette_px, cost.silhouette_stats().area_px);
  EXPECT_GT(whole.shared_px, 0U);
  EXPECT_LT(whole.shared_px, whole.model_px);
  for (int split : {0, 90, 140, kHeight}) {
    const Overlap sum = cost.overlap_in_rows(0, split) + cost.overlap_in_rows(split, kHeight);
    EXPECT_EQ(sum.silhouette_px, whole.silhouette_px) << split;
    EXPECT_EQ(sum.model_px, whole.model_px) << split;
    EXPECT_EQ(sum.shared_px, whole.shared_px) << split;
  }
}

TEST(FitQuality, DropsTheFurtherAShankIsTurnedFromTheSilhouettes) {
  Scene scene;
  const BodyPose truth = stride_pose(0.3F);
  const GrayView silhouette = scene.render(truth);
  float previous = 1.0F;
  for (float deg : {8.0F, 20.0F, 40.0F}) {
    BodyPose wrong = truth;
    wrong.rotation_rad[index_of(BodySegment::kRightShank)] += deg * kRad;
    wrong.rotation_rad[index_of(BodySegment::kRightFoot)] += deg * kRad;
    const float fit = scene.fit(silhouette, wrong);
    EXPECT_LT(fit, previous) << deg;
    previous = fit;
  }
  EXPECT_LT(previous, 0.85F);
}

TEST(FitQuality, DropsWhenTheSilhouetteGainsWhatTheModelDoesNotExplain) {
  Scene scene;
  const BodyPose pose = stride_pose(0.3F);
  GrayView silhouette = scene.render(pose);
  // A shadow-like slab on the belt beside the feet.
  for (int y = 165; y < 175; ++y)
    for (int x = 60; x < 120; ++x)
      silhouette.at(x, y) = 255;
  const float fit = scene.fit(silhouette, pose);
  EXPECT_LT(fit, 0.9F);
  EXPECT_GT(fit, 0.3F);
}

TrackerConfig config(float min_fit) {
  TrackerConfig c;
  c.width_px = kWidth;
  c.height_px = kHeight;
  c.facing = FacingChoice::kRight;
  c.min_fit = min_fit;
  c.generation_window_s = 0;  // the tests count from the first frame
  return c;
}

TEST(FitQuality, TrackingItsOwnRendersFitsNearlyPerfectlyAndNoRunnerFitsNothing) {
  Scene scene;
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config(TrackerConfig{}.min_fit)).is_ok());
  float lowest = 1.0F;
  for (int f = 0; f < 60; ++f) {
    const Result<PoseEstimate> r =
        tracker.track({scene.render(stride_pose(static_cast<float>(f) * 1.4F / 120)), {}});
    ASSERT_TRUE(r.is_ok());
    ASSERT_TRUE(r->valid) << f;
    lowest = std::min(lowest, r->fit);
    EXPECT_LE(r->fit, 1.0F);
  }
  // 0.88 at worst since the search keeps to the range of motion (frames where
  // one knee is nearly straight); above 0.9 before.
  EXPECT_GT(lowest, 0.87F);
  std::vector<std::uint8_t> empty(kWidth * kHeight, 0);
  const Result<PoseEstimate> none = tracker.track({{empty.data(), kWidth, kHeight, kWidth}, {}});
  ASSERT_TRUE(none.is_ok());
  EXPECT_FALSE(none->valid);
  EXPECT_EQ(none->fit, 0.0F);
}

// The gate hides a frame's angles, it does not change the tracking: with
// every frame below min_fit, the same fits come out, all invalid.
TEST(FitQuality, AFrameBelowMinFitIsInvalidButStillTrackedFrom) {
  Scene scene;
  Tracker open, strict;
  ASSERT_TRUE(open.configure(config(0.0F)).is_ok());
  ASSERT_TRUE(strict.configure(config(1.01F)).is_ok());
  for (int f = 0; f < 30; ++f) {
    const GrayView s = scene.render(stride_pose(static_cast<float>(f) * 1.4F / 120));
    const Result<PoseEstimate> a = open.track({s, {}});
    const Result<PoseEstimate> b = strict.track({s, {}});
    ASSERT_TRUE(a.is_ok() && b.is_ok());
    EXPECT_TRUE(a->valid) << f;
    EXPECT_FALSE(b->valid) << f;
    EXPECT_EQ(a->fit, b->fit) << f;
    EXPECT_EQ(b->state, TrackState::kTracking) << f;
  }
}

}  // namespace
}  // namespace stridecam
