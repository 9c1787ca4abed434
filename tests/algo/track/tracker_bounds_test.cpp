// The whole tracker (acquisition, tracking, the wide leg search, recovery and
// the scale calibration) on silhouettes of impossible poses: a right knee
// that bends backwards 35 degrees every stride and a right foot that spins
// whole turns. No output joint leaves the range of motion, every segment
// angle is in (-180, 180], and the search leaves the final guard nothing to
// refuse. Both facings.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algo/body/proportional_model.hpp"
#include "algo/body/range_of_motion.hpp"
#include "algo/track/contract_angles.hpp"
#include "algo/track/tracker.hpp"
#include "tests/algo/track/track_test_scene.hpp"

namespace stridecam {
namespace {

using namespace track_test;  // NOLINT(google-build-using-namespace)
constexpr float kPi = 3.14159265F;

// Image rotations (facing right, + turns the distal end backwards).
BodyPose impossible_pose(int frame, Facing facing) {
  const float w = 2 * kPi * 1.4F * static_cast<float>(frame) / 120.0F;
  const float sign = facing == Facing::kRight ? 1.0F : -1.0F;
  BodyPose p;
  p.rotation_rad[index_of(BodySegment::kTrunk)] = sign * 8 * kRad;
  p.rotation_rad[index_of(BodySegment::kPelvis)] = sign * 8 * kRad;
  for (int side = 0; side < 2; ++side) {
    const float ws = w + static_cast<float>(side) * kPi;
    const float thigh = 10 + 30 * std::sin(ws);
    // The right knee reaches -35 (bent backwards); the left one runs normally.
    const float knee = side == 0 ? 45 - 80 * std::cos(ws) : 45 - 40 * std::cos(ws - 0.5F);
    // The right foot turns a full turn every 100 frames.
    const float foot = side == 0 ? 3.6F * static_cast<float>(frame) : 5 + 20 * std::sin(ws + 0.8F);
    p.rotation_rad[index_of(kLegChain[side][0])] = -sign * thigh * kRad;
    p.rotation_rad[index_of(kLegChain[side][1])] = -sign * (thigh - knee) * kRad;
    p.rotation_rad[index_of(kLegChain[side][2])] = -sign * (thigh - knee + foot) * kRad;
  }
  return p;
}

class ImpossibleSilhouettes : public ::testing::TestWithParam<Facing> {};

TEST_P(ImpossibleSilhouettes, NoOutputLeavesTheRangeOfMotion) {
  const Facing facing = GetParam();
  SilhouetteCanvas canvas(test_model(facing));
  ASSERT_TRUE(canvas.ok());
  const PoseCost& drawer = canvas.drawer();
  TrackerConfig config;
  config.width_px = kWidth;
  config.height_px = kHeight;
  config.facing = facing == Facing::kRight ? FacingChoice::kRight : FacingChoice::kLeft;
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config).is_ok());
  int valid = 0;
  int drawn_outside = 0;
  for (int f = 0; f < 300; ++f) {
    const BodyPose drawn = impossible_pose(f, facing);
    const SegmentTransforms t = segment_transforms(drawer.model(), drawer.trunk_pivot(), drawn);
    const JointAngles drawn_joints = joint_angles_from(
        contract_segment_angles(posed_landmarks(drawer.model(), t), facing, true));
    drawn_outside += within_range_of_motion(drawn_joints, config.range_of_motion) ? 0 : 1;
    Result<PoseEstimate> r = tracker.track({canvas.draw(drawn), {}});
    ASSERT_TRUE(r.is_ok());
    if (!r->valid) continue;
    ++valid;
    EXPECT_TRUE(within_range_of_motion(r->joints, config.range_of_motion))
        << f << ": knees " << r->joints.knee_deg[0] << " " << r->joints.knee_deg[1] << ", ankles "
        << r->joints.ankle_deg[0] << " " << r->joints.ankle_deg[1];
    for (int c = 0; c < kSegmentAngleChannels; ++c) {
      const float a = segment_angle(r->angles, c);
      EXPECT_TRUE(a > -180.0F && a <= 180.0F) << f << " channel " << c << ": " << a;
    }
  }
  EXPECT_GT(drawn_outside, 100);  // the silhouettes do pull outside the range
  EXPECT_GT(valid, 150);          // and the tracker still follows them
  EXPECT_EQ(tracker.out_of_range_frames(), 0);
  EXPECT_GT(tracker.lost_leg_recoveries() + (tracker.calibrated() ? 1 : 0), 0);
}

INSTANTIATE_TEST_SUITE_P(BothFacings, ImpossibleSilhouettes,
                         ::testing::Values(Facing::kRight, Facing::kLeft),
                         [](const ::testing::TestParamInfo<Facing>& p) {
                           return std::string(p.param == Facing::kRight ? "Right" : "Left");
                         });

}  // namespace
}  // namespace stridecam
