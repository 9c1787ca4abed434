// The range search (TrackerConfig::range_search_interval_frames): a leg
// whose silhouette jumps where the per-frame window cannot follow, with no
// jump in uncovered pixels to call it lost (the lost-leg search is off
// here), is found again only by searching it over its whole range now and
// then; without that search it stays where it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "algo/track/contract_angles.hpp"
#include "algo/track/tracker.hpp"
#include "tests/algo/track/track_test_scene.hpp"

namespace stridecam {
namespace {

using namespace track_test;  // NOLINT(google-build-using-namespace)

// Facing right; + turns the distal end backwards. Thigh, knee and foot in
// degrees for both legs.
BodyPose standing_pose(float right_knee_deg) {
  BodyPose p;
  p.rotation_rad[index_of(BodySegment::kTrunk)] = 8 * kRad;
  p.rotation_rad[index_of(BodySegment::kPelvis)] = 8 * kRad;
  const float thigh[2] = {35, -15};
  const float knee[2] = {right_knee_deg, 20};
  for (int side = 0; side < 2; ++side) {
    p.rotation_rad[index_of(kLegChain[side][0])] = -thigh[side] * kRad;
    p.rotation_rad[index_of(kLegChain[side][1])] = -(thigh[side] - knee[side]) * kRad;
    p.rotation_rad[index_of(kLegChain[side][2])] = -(thigh[side] - knee[side] + 5) * kRad;
  }
  return p;
}

// The worse knee's error after 20 frames of the right one folded (140
// degrees, the shank up behind the thigh) and 120 (1 s: a dozen searches of each
// leg by default) nearly straight (30). Every angle between puts the shank
// where the silhouette has nothing, so the frame window's search stays
// folded, its shank's pixels still inside the thigh's.
float knee_error_after_the_fold(int range_search_interval_frames) {
  SilhouetteCanvas canvas(test_model(Facing::kRight));
  EXPECT_TRUE(canvas.ok());
  const PoseCost& drawer = canvas.drawer();
  TrackerConfig config;
  config.width_px = kWidth;
  config.height_px = kHeight;
  config.facing = FacingChoice::kRight;
  config.lost_leg_factor = 1e6F;  // never lost: only the range search can find the leg
  config.mismatch_rise = 1.0F;    // nor the runner: no re-acquisition
  config.max_mismatch_fraction = 1.0F;
  config.range_search_interval_frames = range_search_interval_frames;

  Tracker tracker;
  EXPECT_TRUE(tracker.configure(config).is_ok());
  EXPECT_TRUE(tracker.set_model(test_model(Facing::kRight)).is_ok());
  float error = 180;
  for (int f = 0; f < 140; ++f) {
    const BodyPose drawn = standing_pose(f < 20 ? 140.0F : 30.0F);
    const SegmentTransforms t = segment_transforms(drawer.model(), drawer.trunk_pivot(), drawn);
    const JointAngles truth = joint_angles_from(
        contract_segment_angles(posed_landmarks(drawer.model(), t), Facing::kRight, true));
    Result<PoseEstimate> r = tracker.track({canvas.draw(drawn), {}});
    EXPECT_TRUE(r.is_ok());
    if (!r.is_ok() || !r->valid) {
      error = 180;
      continue;
    }
    // Without luma the sides are not told apart: the better labelling, and
    // the worse knee in it.
    auto worse_knee = [&](int swap) {
      const float e0 = std::abs(r->joints.knee_deg[swap] - truth.knee_deg[0]);
      const float e1 = std::abs(r->joints.knee_deg[1 - swap] - truth.knee_deg[1]);
      return e0 > e1 ? e0 : e1;
    };
    error = std::min(worse_knee(0), worse_knee(1));
  }
  return error;
}

TEST(TrackerRangeSearch, FindsALegTheFrameWindowCannotFollow) {
  EXPECT_LT(knee_error_after_the_fold(TrackerConfig{}.range_search_interval_frames), 10.0F);
}

TEST(TrackerRangeSearch, WithoutItTheLegStaysWhereItWas) {
  EXPECT_GT(knee_error_after_the_fold(0), 40.0F);
}

}  // namespace
}  // namespace stridecam
