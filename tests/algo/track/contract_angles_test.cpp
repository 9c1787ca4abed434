#include "algo/track/contract_angles.hpp"

#include <gtest/gtest.h>

namespace stridecam {
namespace {

// A hand-placed pose facing right: trunk leaning forward 10 degrees, right
// thigh 30 degrees ahead, right knee bent 40, right foot flat; the left leg
// straight down with the toe pointing down.
std::array<Point2f, kLandmarkCount> sample_pose() {
  std::array<Point2f, kLandmarkCount> p{};
  auto set = [&p](Landmark l, float x, float y) { p[index_of(l)] = {x, y}; };
  set(Landmark::kRightHip, 100, 100);
  set(Landmark::kLeftHip, 100, 100);
  set(Landmark::kNeck, 100 + 50 * 0.17364818F, 100 - 50 * 0.98480775F);  // 10 deg forward
  set(Landmark::kLumbosacral, 95, 90);
  set(Landmark::kRightKnee, 100 + 40 * 0.5F, 100 + 40 * 0.8660254F);  // thigh +30
  const Point2f knee = p[index_of(Landmark::kRightKnee)];
  set(Landmark::kRightAnkle, knee.x - 40 * 0.17364818F, knee.y + 40 * 0.98480775F);  // shank -10
  const Point2f ankle = p[index_of(Landmark::kRightAnkle)];
  set(Landmark::kRightHeel, ankle.x - 5, ankle.y + 5);
  set(Landmark::kRightToe, ankle.x + 20, ankle.y + 5);  // flat: +90
  set(Landmark::kLeftKnee, 100, 140);
  set(Landmark::kLeftAnkle, 100, 180);
  set(Landmark::kLeftHeel, 100, 180);
  set(Landmark::kLeftToe, 100, 200);  // pointing down: 0
  return p;
}

TEST(ContractAngles, FacingRightFollowsTheContract) {
  const SegmentAngles a = contract_segment_angles(sample_pose(), Facing::kRight, true);
  EXPECT_NEAR(a.trunk_deg, 10, 1e-3);
  EXPECT_NEAR(a.pelvis_deg, -26.565F, 1e-2);  // lumbosacral behind the hips
  EXPECT_NEAR(a.thigh_deg[kRight], 30, 1e-3);
  EXPECT_NEAR(a.shank_deg[kRight], -10, 1e-3);
  EXPECT_NEAR(a.foot_deg[kRight], 90, 1e-3);
  EXPECT_NEAR(a.thigh_deg[kLeft], 0, 1e-3);
  EXPECT_NEAR(a.foot_deg[kLeft], 0, 1e-3);
  const JointAngles j = joint_angles_from(a);
  EXPECT_NEAR(j.knee_deg[kRight], 40, 1e-3);
  EXPECT_NEAR(j.hip_deg[kRight], 40, 1e-3);
  EXPECT_NEAR(j.ankle_deg[kRight], 10, 1e-3);
}

TEST(ContractAngles, MirroredImageFacingLeftGivesTheSameAngles) {
  std::array<Point2f, kLandmarkCount> p = sample_pose();
  for (Point2f& q : p)
    q.x = 320 - q.x;
  const SegmentAngles a = contract_segment_angles(p, Facing::kLeft, true);
  EXPECT_NEAR(a.trunk_deg, 10, 1e-3);
  EXPECT_NEAR(a.thigh_deg[kRight], 30, 1e-3);
  EXPECT_NEAR(a.foot_deg[kRight], 90, 1e-3);
}

TEST(ContractAngles, SwappedSidesExchangeTheLegs) {
  const SegmentAngles a = contract_segment_angles(sample_pose(), Facing::kRight, false);
  EXPECT_NEAR(a.thigh_deg[kLeft], 30, 1e-3);
  EXPECT_NEAR(a.thigh_deg[kRight], 0, 1e-3);
}

// Each angle has one value per orientation, whatever came before (a series
// unwrapped from an earlier, wrong pose kept a 360-degree offset for good):
// every segment, the foot too, in (-180, 180] (the contract's range).
TEST(ContractAngles, FootReadsFromMinus180To180) {
  std::array<Point2f, kLandmarkCount> p = sample_pose();
  const Point2f heel = p[index_of(Landmark::kRightHeel)];
  auto foot_towards = [&](float dx, float dy, Facing facing) {
    p[index_of(Landmark::kRightToe)] = {heel.x + dx, heel.y + dy};
    return contract_segment_angles(p, facing, true).foot_deg[kRight];
  };
  EXPECT_NEAR(foot_towards(10, 0, Facing::kRight), 90, 1e-3);      // flat, toe ahead
  EXPECT_NEAR(foot_towards(-10, -1, Facing::kRight), -95.7, 0.1);  // toe raised past vertical
  EXPECT_NEAR(foot_towards(-10, 1, Facing::kRight), -84.3, 0.1);   // toe down, behind the heel
  // Toe straight up: +180 either way, never -180 (facing left reads forward = -0).
  EXPECT_EQ(foot_towards(0, -10, Facing::kRight), 180.0F);
  EXPECT_EQ(foot_towards(0, -10, Facing::kLeft), 180.0F);
}

// Joints of wrapped segments are wrapped too: a foot just past +180 (read
// -179) over a shank at 0 is an ankle of +91, not -269.
TEST(ContractAngles, JointsOfWrappedSegmentsAreWrapped) {
  SegmentAngles a;
  a.foot_deg[kRight] = -179;
  a.thigh_deg[kLeft] = 170;
  a.shank_deg[kLeft] = -175;  // knee 345 -> -15
  const JointAngles j = joint_angles_from(a);
  EXPECT_FLOAT_EQ(j.ankle_deg[kRight], 91);
  EXPECT_FLOAT_EQ(j.knee_deg[kLeft], -15);
}

// A camera rolled by 5 degrees (the belt sinking towards the runner's front):
// the trunk and pelvis lose the roll, the legs gain it, each wrapped; the
// joint angles are the same before and after.
TEST(ContractAngles, LevellingARolledCameraKeepsTheJoints) {
  SegmentAngles a{12, -178, {30, 20}, {-10, 178}, {95, 90}};
  const JointAngles before = joint_angles_from(a);
  level_segment_angles(a, 5);
  EXPECT_FLOAT_EQ(a.trunk_deg, 7);
  EXPECT_FLOAT_EQ(a.pelvis_deg, 177);  // -183, wrapped
  EXPECT_FLOAT_EQ(a.thigh_deg[kRight], 35);
  EXPECT_FLOAT_EQ(a.shank_deg[kLeft], -177);  // 183, wrapped
  EXPECT_FLOAT_EQ(a.foot_deg[kLeft], 95);
  const JointAngles after = joint_angles_from(a);
  for (int side = 0; side < 2; ++side) {
    EXPECT_FLOAT_EQ(after.hip_deg[side], before.hip_deg[side]);
    EXPECT_FLOAT_EQ(after.knee_deg[side], before.knee_deg[side]);
    EXPECT_FLOAT_EQ(after.ankle_deg[side], before.ankle_deg[side]);
  }
}

// The channels run in angles.csv's column order, each naming its own field.
TEST(ContractAngles, ChannelsFollowTheCsvColumns) {
  SegmentAngles a{1, 2, {3, 4}, {5, 6}, {7, 8}};  // right before left
  for (int c = 0; c < kSegmentAngleChannels; ++c)
    EXPECT_EQ(segment_angle(a, c), static_cast<float>(c + 1)) << c;
  segment_angle(a, 6) = 90;
  EXPECT_EQ(a.foot_deg[kRight], 90);
}

}  // namespace
}  // namespace stridecam
