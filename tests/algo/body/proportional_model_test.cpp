#include "algo/body/proportional_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stridecam {
namespace {

ProportionalModelSpec spec_for(Facing facing) {
  ProportionalModelSpec spec;
  spec.stature_px = 120;
  spec.facing = facing;
  spec.floor_below_hip_px = {160, 170};
  spec.width_px = 320;
  spec.height_px = 180;
  return spec;
}

TEST(ProportionalModel, IsWellFormedAndFollowsWinter) {
  const BodyModel m = proportional_body_model(spec_for(Facing::kRight));
  ASSERT_TRUE(is_well_formed(m));
  // Joint heights above the barefoot floor: hip 0.530 H, knee 0.285 H, ankle
  // 0.039 H; the shoe's sole (on the image floor, y = 170) is 0.021 H lower.
  EXPECT_NEAR(170 - landmark(m, Landmark::kRightHip).y, (0.530F + 0.021F) * 120, 0.01F);
  EXPECT_NEAR(170 - landmark(m, Landmark::kLeftKnee).y, (0.285F + 0.021F) * 120, 0.01F);
  EXPECT_NEAR(170 - landmark(m, Landmark::kRightAnkle).y, (0.039F + 0.021F) * 120, 0.01F);
  EXPECT_NEAR(170 - landmark(m, Landmark::kRightHeel).y, 0.0F, 0.01F);
  // Shoe length 0.158 H, toe ahead of the heel (facing right = +x).
  const float foot = landmark(m, Landmark::kRightToe).x - landmark(m, Landmark::kRightHeel).x;
  EXPECT_NEAR(foot, 0.158F * 120, 0.01F);
  // Thighs are about 0.245 H long and a sixth of that deep or more.
  EXPECT_GT(polygon_area_px2(m.shapes[index_of(BodySegment::kRightThigh)].polygons[0]),
            0.245F * 120 * 0.06F * 120);
}

TEST(ProportionalModel, FacingLeftIsTheMirrorImage) {
  const BodyModel right = proportional_body_model(spec_for(Facing::kRight));
  const BodyModel left = proportional_body_model(spec_for(Facing::kLeft));
  ASSERT_TRUE(is_well_formed(left));
  EXPECT_EQ(left.facing, Facing::kLeft);
  const BodyModel mirrored_right = mirrored(right, 160);
  ASSERT_TRUE(is_well_formed(mirrored_right));
  for (int i = 0; i < kLandmarkCount; ++i) {
    EXPECT_NEAR(mirrored_right.landmarks[i].x, left.landmarks[i].x, 1e-3F);
    EXPECT_NEAR(mirrored_right.landmarks[i].y, left.landmarks[i].y, 1e-3F);
  }
  EXPECT_NEAR(trunk_centroid(mirrored_right).x, trunk_centroid(left).x, 1e-3F);
}

TEST(ProportionalModel, ScalingScalesAreasByTheSquare) {
  const BodyModel m = proportional_body_model(spec_for(Facing::kRight));
  const BodyModel half = scaled(m, 0.5F, 160, 90);
  EXPECT_EQ(half.width_px, 160);
  const float a = polygon_area_px2(m.shapes[0].polygons[0]);
  const float b = polygon_area_px2(half.shapes[0].polygons[0]);
  EXPECT_NEAR(b, 0.25F * a, 1e-2F);
}

TEST(BodyChain, EveryNonTrunkSegmentPivotsOnALandmarkOfItsParent) {
  for (int i = 1; i < kBodySegmentCount; ++i) {
    const auto s = static_cast<BodySegment>(i);
    const int parent = parent_segment(s);
    ASSERT_GE(parent, 0);
    EXPECT_LT(parent, i);  // parents first: transforms can be built in order
    EXPECT_EQ(index_of(landmark_owner(pivot_landmark(s))), parent) << segment_name(s);
  }
  EXPECT_EQ(parent_segment(BodySegment::kTrunk), -1);
}

}  // namespace
}  // namespace stridecam
