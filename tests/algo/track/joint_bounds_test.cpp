// The range of motion in the search (pose_search.hpp): the rotations' signs
// against the contract's joint angles for both facings, measured from the
// posed landmarks; and no stage returns a pose outside the bounds, even
// when the silhouette was drawn with a knee bent backwards, a foot turned
// 200 degrees or a hip stretched behind the trunk.
#include <gtest/gtest.h>

#include <vector>

#include "algo/body/proportional_model.hpp"
#include "algo/body/range_of_motion.hpp"
#include "algo/track/contract_angles.hpp"
#include "algo/track/pose_cost.hpp"
#include "algo/track/pose_search.hpp"
#include "tests/algo/track/track_test_scene.hpp"

namespace stridecam {
namespace {

using namespace track_test;  // NOLINT(google-build-using-namespace)

// Contract angles wanted for one leg (degrees), the other leg and trunk at
// a mid-stance default.
struct LegAngles {
  float thigh = 10, knee = 30, ankle = 0;
};

class JointBounds : public ::testing::TestWithParam<Facing> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(cost_.configure(kWidth, kHeight).is_ok());
    cost_.set_model(test_model(GetParam()));
    search_.set_model_geometry(cost_.model(), range_);
    search_.set_rotation_limit(120 * kRad);
    search_.set_prior_px(0);
    words_.assign(BitMaskView::words_for(kWidth, kHeight), 0);
    observed_ = BitMaskView::over(words_, kWidth, kHeight);
    ref_ = angles(BodyPose{});
  }

  SegmentAngles angles(const BodyPose& pose) const {
    const SegmentTransforms t = segment_transforms(cost_.model(), cost_.trunk_pivot(), pose);
    return contract_segment_angles(posed_landmarks(cost_.model(), t), GetParam(), true);
  }
  JointAngles joints(const BodyPose& pose) const { return joint_angles_from(angles(pose)); }

  // The rotations that give these contract angles; built from the measured
  // reference pose, so a sign error shows in the measured angles (checked).
  BodyPose pose_with(float trunk_deg, const LegAngles& chain0, const LegAngles& chain1) const {
    const float s = GetParam() == Facing::kRight ? 1.0F : -1.0F;
    const JointAngles ref_j = joint_angles_from(ref_);
    BodyPose p;
    // An upward axis (the trunk) turns forward with +s; a downward one backward.
    const float trunk_rot = s * (trunk_deg - ref_.trunk_deg) * kRad;
    p.rotation_rad[index_of(BodySegment::kTrunk)] = trunk_rot;
    p.rotation_rad[index_of(BodySegment::kPelvis)] = trunk_rot;
    const LegAngles legs[2] = {chain0, chain1};
    for (int c = 0; c < 2; ++c) {
      const float thigh = -s * (legs[c].thigh - ref_.thigh_deg[c]) * kRad;
      const float shank = thigh + s * (legs[c].knee - ref_j.knee_deg[c]) * kRad;
      const float foot = shank - s * (legs[c].ankle - ref_j.ankle_deg[c]) * kRad;
      p.rotation_rad[index_of(kLegChain[c][0])] = thigh;
      p.rotation_rad[index_of(kLegChain[c][1])] = shank;
      p.rotation_rad[index_of(kLegChain[c][2])] = foot;
    }
    return p;
  }

  void observe(const BodyPose& pose) {
    RowRange rows;
    cost_.draw_segments(pose, kAll, observed_, &rows);
    cost_.set_silhouette_bits(observed_);
  }

  bool inside(const BodyPose& pose) const { return within_range_of_motion(joints(pose), range_); }

  RangeOfMotion range_;
  PoseCost cost_;
  PoseSearch search_{cost_};
  std::vector<std::uint64_t> words_;
  BitMaskView observed_;
  SegmentAngles ref_;
};

// The knee flexes one way only: the pose built with +60 flexion measures +60
// and is left alone; the one built with -60 is folded back to the knee's end.
TEST_P(JointBounds, ProjectionKeepsAFlexedKneeAndStopsABackwardOne) {
  const BodyPose flexed = pose_with(8, {20, 60, 0}, {}), backward = pose_with(8, {20, -60, 0}, {});
  ASSERT_NEAR(angles(flexed).trunk_deg, 8, 0.01);
  ASSERT_NEAR(joints(flexed).knee_deg[0], 60, 0.01);
  ASSERT_NEAR(joints(backward).knee_deg[0], -60, 0.01);
  BodyPose p = flexed;
  search_.project_into_range(&p);
  for (int i = 0; i < kBodySegmentCount; ++i)
    EXPECT_EQ(p.rotation_rad[i], flexed.rotation_rad[i]) << i;
  p = backward;
  search_.project_into_range(&p);
  EXPECT_NEAR(joints(p).knee_deg[0], range_.knee_min_deg, 0.1);
  EXPECT_NEAR(joints(p).hip_deg[0], 28, 0.01);  // the thigh did not move
  EXPECT_TRUE(inside(p));
}

// Dorsiflexion + and plantarflexion - each stop at their own end, and the
// hip's flexion and extension at theirs (the hip from the trunk line).
TEST_P(JointBounds, ProjectionStopsEachJointAtTheEndItPassed) {
  BodyPose p = pose_with(8, {20, 30, 70}, {0, 20, -80});
  ASSERT_NEAR(joints(p).ankle_deg[0], 70, 0.01);
  ASSERT_NEAR(joints(p).ankle_deg[1], -80, 0.01);
  search_.project_into_range(&p);
  EXPECT_NEAR(joints(p).ankle_deg[0], range_.ankle_max_deg, 0.1);
  EXPECT_NEAR(joints(p).ankle_deg[1], range_.ankle_min_deg, 0.1);
  p = pose_with(8, {140, 30, 0}, {-60, 20, 0});
  ASSERT_NEAR(joints(p).hip_deg[0], 148, 0.01);
  ASSERT_NEAR(joints(p).hip_deg[1], -52, 0.01);
  search_.project_into_range(&p);
  EXPECT_NEAR(joints(p).hip_deg[0], range_.hip_max_deg, 0.1);
  EXPECT_NEAR(joints(p).hip_deg[1], range_.hip_min_deg, 0.1);
  EXPECT_NEAR(joints(p).knee_deg[0], 30, 0.01);  // the joints below keep their angles
  EXPECT_TRUE(inside(p));
}

// A silhouette drawn with the knee bent backwards 40 degrees: a wide leg
// search (the recovery's) pulls the knee as far as it may and no further.
TEST_P(JointBounds, LegSearchNeverBendsAKneeBackwards) {
  const BodyPose drawn = pose_with(8, {25, -40, 0}, {-10, 20, 0});
  ASSERT_NEAR(joints(drawn).knee_deg[0], -40, 0.01);
  observe(drawn);
  BodyPose pose = pose_with(8, {25, 30, 0}, {-10, 20, 0});
  SearchWindow wide;
  wide.leg_rad = {2.6F, 2.8F, 1.8F};
  search_.search_leg(0, pose, wide, {24, 12}, &pose);
  const JointAngles j = joints(pose);
  EXPECT_TRUE(inside(pose)) << j.hip_deg[0] << " " << j.knee_deg[0] << " " << j.ankle_deg[0];
  // The drawn pose fits exactly: the silhouette pulls outside the bounds.
  EXPECT_EQ(cost_.full_mismatch(drawn), 0U);
  EXPECT_GT(cost_.full_mismatch(pose), 0U);
}

// A silhouette whose foot is turned 200 degrees from the shank (toe up and
// back): the foot stage keeps the ankle inside -60..+45.
TEST_P(JointBounds, FootSearchNeverTurnsTheFootPastTheAnkle) {
  const float s = GetParam() == Facing::kRight ? 1.0F : -1.0F;
  BodyPose drawn = pose_with(8, {10, 30, 0}, {-10, 20, 0});
  drawn.rotation_rad[index_of(BodySegment::kRightFoot)] += s * 200 * kRad;
  ASSERT_FALSE(inside(drawn));
  observe(drawn);
  BodyPose pose = pose_with(8, {10, 30, 0}, {-10, 20, 0});
  SearchWindow wide;
  wide.leg_rad = {0, 0, 200 * kRad};
  wide.ankle_slack_px = 0;
  search_.search_foot(0, pose, wide, {24, 12}, &pose);
  EXPECT_TRUE(inside(pose)) << joints(pose).ankle_deg[0];
  search_.search_leg(0, pose, wide, {24, 12}, &pose);
  EXPECT_TRUE(inside(pose)) << joints(pose).ankle_deg[0];
}

// The trunk stage moves the hips too (hip = thigh + trunk): drawn leaning
// back 35 degrees over a thigh 25 behind (a hip of -60), the trunk is
// stopped where the hip reaches its extension limit.
TEST_P(JointBounds, TrunkSearchKeepsTheHipsInRange) {
  const BodyPose drawn = pose_with(-35, {-25, 20, 0}, {20, 30, 0});
  ASSERT_NEAR(joints(drawn).hip_deg[0], -60, 0.01);
  observe(drawn);
  BodyPose pose = pose_with(5, {-25, 20, 0}, {20, 30, 0});
  SearchWindow wide;
  wide.translation_px = 6;
  wide.trunk_rad = 45 * kRad;
  wide.pelvis_rad = 15 * kRad;
  search_.search_trunk(pose, wide, {32, 20}, &pose);
  const JointAngles j = joints(pose);
  EXPECT_TRUE(inside(pose)) << j.hip_deg[0] << " " << j.hip_deg[1];
  EXPECT_LT(angles(pose).trunk_deg, 0);  // it was pulled back, as far as the hip allows
}

INSTANTIATE_TEST_SUITE_P(BothFacings, JointBounds, ::testing::Values(Facing::kRight, Facing::kLeft),
                         [](const ::testing::TestParamInfo<Facing>& p) {
                           return std::string(p.param == Facing::kRight ? "Right" : "Left");
                         });

}  // namespace
}  // namespace stridecam
