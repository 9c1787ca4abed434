#include "algo/pipeline/stance_foot_keep_out.hpp"

#include <gtest/gtest.h>

namespace stridecam {
namespace {

// A model whose feet reach 8 px from the ankle (heel 4 px behind, toe 8 px
// ahead): the disc's radius is a quarter more, 10 px.
BodyModel model_facing(Facing facing) {
  BodyModel m;
  m.width_px = 160;
  m.height_px = 90;
  m.facing = facing;
  const float ahead = facing == Facing::kRight ? 1.0F : -1.0F;
  m.landmarks[index_of(Landmark::kRightAnkle)] = {50, 80};
  m.landmarks[index_of(Landmark::kRightHeel)] = {50 - 4 * ahead, 82};
  m.landmarks[index_of(Landmark::kRightToe)] = {50 + 8 * ahead, 80};
  m.landmarks[index_of(Landmark::kLeftAnkle)] = {52, 78};
  m.landmarks[index_of(Landmark::kLeftHeel)] = {52 - 4 * ahead, 80};
  m.landmarks[index_of(Landmark::kLeftToe)] = {52 + 8 * ahead, 78};
  return m;
}

PoseEstimate pose_with_ankles(Point2f right, Point2f left) {
  PoseEstimate p;
  p.valid = true;
  p.landmarks[index_of(Landmark::kRightAnkle)] = right;
  p.landmarks[index_of(Landmark::kLeftAnkle)] = left;
  return p;
}

class AStanceFootKeepOut : public ::testing::Test {
 protected:
  void SetUp() override {
    SegmenterConfig config;
    ASSERT_TRUE(segmenter.configure(config, 320, 180).is_ok());
  }
  Segmenter segmenter;
  StanceFootKeepOut feet;
};

TEST_F(AStanceFootKeepOut, KeepsOutOnlyTheFootTheBeltCarriesBackwards) {
  for (const Facing facing : {Facing::kRight, Facing::kLeft}) {
    const BodyModel model = model_facing(facing);
    const float ahead = facing == Facing::kRight ? 1.0F : -1.0F;
    feet.reset();
    const PoseEstimate first = pose_with_ankles({100, 150}, {120, 140});
    feet.update(&first, model, segmenter);
    EXPECT_TRUE(segmenter.noise_keep_out().empty()) << "no motion known from one pose";
    // The right foot moves back 2 px (stance), the left forwards 6 px (swing).
    const PoseEstimate second = pose_with_ankles({100 - 2 * ahead, 150}, {120 + 6 * ahead, 138});
    feet.update(&second, model, segmenter);
    ASSERT_EQ(segmenter.noise_keep_out().size(), 1U);
    const BlockNoise::KeepOut disc = segmenter.noise_keep_out()[0];
    EXPECT_FLOAT_EQ(disc.x, 100 - 2 * ahead);
    EXPECT_FLOAT_EQ(disc.y, 150);
    EXPECT_FLOAT_EQ(disc.radius, 10.0F);
  }
}

TEST_F(AStanceFootKeepOut, ForgetsTheFeetWhenAFrameHasNoPose) {
  const BodyModel model = model_facing(Facing::kRight);
  const PoseEstimate first = pose_with_ankles({100, 150}, {120, 140});
  const PoseEstimate back = pose_with_ankles({98, 150}, {118, 140});
  feet.update(&first, model, segmenter);
  feet.update(&back, model, segmenter);
  EXPECT_EQ(segmenter.noise_keep_out().size(), 2U);
  feet.update(nullptr, model, segmenter);
  EXPECT_TRUE(segmenter.noise_keep_out().empty());
  // Motion is measured between consecutive poses only.
  feet.update(&first, model, segmenter);
  EXPECT_TRUE(segmenter.noise_keep_out().empty());
}

}  // namespace
}  // namespace stridecam
