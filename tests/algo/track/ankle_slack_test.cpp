// The foot's joint slack: how it moves the shoe (and only the shoe), that the
// foot-only leg stage counts the same whole-image mismatch as a full drawing,
// and that the foot stage finds a shoe displaced from the shank's ankle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algo/body/proportional_model.hpp"
#include "algo/track/body_pose.hpp"
#include "algo/track/pose_cost.hpp"
#include "algo/track/pose_search.hpp"
#include "algo/track/tracker.hpp"
#include "tests/algo/track/track_test_scene.hpp"

namespace stridecam {
namespace {

using namespace track_test;  // NOLINT(google-build-using-namespace)

BodyModel model() {
  return test_model();
}

// Mid-swing-ish: both legs bent, feet off the ground.
BodyPose bent_pose() {
  BodyPose p;
  p.rotation_rad[index_of(BodySegment::kTrunk)] = 6 * kRad;
  for (int chain = 0; chain < 2; ++chain) {
    const float thigh = chain == 0 ? -25.0F : 15.0F;
    p.rotation_rad[index_of(kLegChain[chain][0])] = thigh * kRad;
    p.rotation_rad[index_of(kLegChain[chain][1])] = (thigh + 40) * kRad;
    p.rotation_rad[index_of(kLegChain[chain][2])] = (thigh + 30) * kRad;
  }
  return p;
}

std::array<Point2f, kLandmarkCount> landmarks(const BodyModel& m, const BodyPose& pose) {
  return posed_landmarks(m, segment_transforms(m, trunk_centroid(m), pose));
}

TEST(AnkleSlack, MovesTheShoeAndNothingElse) {
  const BodyModel m = model();
  const BodyPose rigid = bent_pose();
  BodyPose slack = rigid;
  slack.ankle_slack_px[0] = {3.0F, -2.0F};
  const auto a = landmarks(m, rigid);
  const auto b = landmarks(m, slack);
  for (int i = 0; i < kLandmarkCount; ++i) {
    const auto l = static_cast<Landmark>(i);
    const bool right_shoe = l == Landmark::kRightHeel || l == Landmark::kRightToe;
    EXPECT_NEAR(b[i].x - a[i].x, right_shoe ? 3.0F : 0.0F, 1e-4F) << i;
    EXPECT_NEAR(b[i].y - a[i].y, right_shoe ? -2.0F : 0.0F, 1e-4F) << i;
  }
  // The leg stage's chain transforms place the foot where the whole-body ones do.
  const SegmentTransforms t = segment_transforms(m, trunk_centroid(m), slack);
  Rigid2 chain[3];
  chain_transforms(m, t[index_of(BodySegment::kPelvis)], slack, kLegChain[0], chain);
  const Rigid2& foot = t[index_of(BodySegment::kRightFoot)];
  EXPECT_NEAR(chain[2].tx, foot.tx, 1e-4F);
  EXPECT_NEAR(chain[2].ty, foot.ty, 1e-4F);
  // Exchanging the legs exchanges their slack.
  const BodyPose swapped = with_legs_swapped(slack);
  EXPECT_EQ(swapped.ankle_slack_px[1].x, 3.0F);
  EXPECT_EQ(swapped.ankle_slack_px[0].x, 0.0F);
}

class FootStage : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(cost_.configure(kWidth, kHeight).is_ok());
    cost_.set_model(model());
    words_.assign(BitMaskView::words_for(kWidth, kHeight), 0);
    observed_ = BitMaskView::over(words_, kWidth, kHeight);
  }
  void observe(const BodyPose& pose) {
    RowRange rows;
    cost_.draw_segments(pose, kAll, observed_, &rows);
    cost_.set_silhouette_bits(observed_);
  }

  PoseCost cost_;
  std::vector<std::uint64_t> words_;
  BitMaskView observed_;
};

TEST_F(FootStage, FootOnlyStageCountsTheWholeImage) {
  BodyPose truth = bent_pose();
  truth.ankle_slack_px[1] = {-1.5F, 1.0F};
  observe(truth);
  cost_.set_floor(cost_.silhouette_stats().rows.last - 2, 2);
  for (int chain = 0; chain < 2; ++chain) {
    cost_.begin_leg_stage(truth, chain, 2);
    for (const float turn : {-0.3F, 0.0F, 0.2F}) {
      BodyPose trial = truth;
      trial.rotation_rad[index_of(kLegChain[chain][2])] += turn;
      trial.ankle_slack_px[chain].x += 2.0F * turn;
      EXPECT_EQ(cost_.leg_mismatch(trial), cost_.full_mismatch(trial)) << chain << " " << turn;
    }
  }
}

TEST_F(FootStage, FindsAShoeDisplacedFromTheShanksAnkle) {
  BodyPose truth = bent_pose();
  truth.ankle_slack_px[0] = {2.0F, -1.5F};
  observe(truth);
  PoseSearch search(cost_);
  search.set_model_geometry(cost_.model(), RangeOfMotion{});
  search.set_ankle_slack_limit(3.0F);
  search.set_prior_px(0.0F);
  BodyPose start = truth;
  start.ankle_slack_px[0] = {};
  start.rotation_rad[index_of(BodySegment::kRightFoot)] += 8 * kRad;
  const std::uint32_t before = cost_.full_mismatch(start);
  SearchWindow window;
  window.leg_rad = {0, 0, 12 * kRad};
  window.ankle_slack_px = 3.0F;
  BodyPose found = start;
  search.search_foot(0, start, window, {24, 20}, &found);
  EXPECT_LT(cost_.full_mismatch(found), before / 4);
  EXPECT_NEAR(found.ankle_slack_px[0].x, 2.0F, 0.75F);
  EXPECT_NEAR(found.ankle_slack_px[0].y, -1.5F, 0.75F);
  EXPECT_NEAR(found.rotation_rad[index_of(BodySegment::kRightFoot)],
              truth.rotation_rad[index_of(BodySegment::kRightFoot)], 3 * kRad);
  // Only the right foot moved.
  for (const BodySegment s : kAll) {
    if (s != BodySegment::kRightFoot) {
      EXPECT_EQ(found.rotation_rad[index_of(s)], start.rotation_rad[index_of(s)]);
    }
  }
  EXPECT_EQ(found.ankle_slack_px[1].x, 0.0F);
  // No slack allowed: the shoe cannot reach it.
  search.set_ankle_slack_limit(0.0F);
  BodyPose rigid = start;
  search.search_foot(0, start, window, {24, 20}, &rigid);
  EXPECT_EQ(rigid.ankle_slack_px[0].x, 0.0F);
  EXPECT_GT(cost_.full_mismatch(rigid), cost_.full_mismatch(found));
}

TEST(AnkleSlack, TrackerChecksTheFootStageSettings) {
  TrackerConfig c;
  Tracker tracker;
  EXPECT_TRUE(tracker.configure(c).is_ok());
  c.foot_particles = 0;  // no foot stage
  EXPECT_TRUE(tracker.configure(c).is_ok());
  c.foot_particles = 1;
  EXPECT_FALSE(tracker.configure(c).is_ok());
  c.foot_particles = 6;
  c.ankle_slack_fraction = -0.01F;
  EXPECT_FALSE(tracker.configure(c).is_ok());
  c.ankle_slack_fraction = NAN;
  EXPECT_FALSE(tracker.configure(c).is_ok());
}

}  // namespace
}  // namespace stridecam
