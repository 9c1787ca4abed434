// The floor along the belt's slope: BeltFloor's line from the silhouette's
// lowest rows, and PoseCost's floor and sole band along a slanted line,
// counted pixel by pixel here.
#include "algo/track/belt_floor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "algo/track/pose_cost.hpp"
#include "tests/algo/track/track_test_scene.hpp"

namespace stridecam {
namespace {

using namespace track_test;  // NOLINT(google-build-using-namespace)

// A bit mask with one "sole" blob: `length` px wide, 3 rows up from `bottom`.
struct SoleMask {
  std::vector<std::uint64_t> words =
      std::vector<std::uint64_t>(BitMaskView::words_for(kWidth, kHeight));
  BitMaskView bits = BitMaskView::over(words, kWidth, kHeight);
  void draw(int x0, int length, int bottom) {
    std::fill(words.begin(), words.end(), 0U);
    for (int x = x0; x < x0 + length; ++x)
      for (int y = bottom - 2; y <= bottom; ++y)
        bits.set(x, y, true);
  }
};

TEST(BeltFloor, LevelItIsTheLowestRowOfRecentFramesLettingGoSlowly) {
  BeltFloor floor;
  ASSERT_TRUE(floor.configure(kWidth, 0.25F).is_ok());
  EXPECT_LT(floor.line().row, 0.0F);  // nothing seen yet
  SoleMask m;
  m.draw(100, 20, 150);
  floor.observe(m.bits, {148, 151}, 0.0F);
  EXPECT_FLOAT_EQ(floor.line().row, 150.0F);
  m.draw(200, 20, 140);  // a foot higher up, elsewhere: the floor lets go at 0.25 px a frame
  for (int i = 1; i <= 8; ++i) {
    floor.observe(m.bits, {138, 141}, 0.0F);
    EXPECT_FLOAT_EQ(floor.line().row, 150.0F - 0.25F * static_cast<float>(i));
  }
  m.draw(40, 10, 152);  // a lower one at once
  floor.observe(m.bits, {150, 153}, 0.0F);
  EXPECT_FLOAT_EQ(floor.line().row, 152.0F);
  // An empty frame changes nothing.
  floor.observe(m.bits, {}, 0.0F);
  EXPECT_FLOAT_EQ(floor.line().row, 152.0F);
}

TEST(BeltFloor, SlantedItRestsOnTheStanceFeetAlongTheBelt) {
  constexpr float kSlope = -0.08F;  // the belt rises to the right
  const auto belt = [](int x) { return 120.0F + kSlope * (static_cast<float>(x) - 160.0F); };
  BeltFloor floor;
  ASSERT_TRUE(floor.configure(kWidth, 0.0F).is_ok());
  SoleMask m;
  // A stance foot carried along the belt: its sole on the belt's row.
  for (int x0 = 200; x0 >= 100; x0 -= 4) {
    const int bottom = static_cast<int>(std::floor(belt(x0 + 10) + 0.5F));
    m.draw(x0 + 9, 3, bottom);
    floor.observe(m.bits, {bottom - 2, bottom + 1}, kSlope);
  }
  const FloorLine line = floor.line();
  EXPECT_FLOAT_EQ(line.slope, kSlope);
  for (int x = 110; x <= 210; x += 10)
    EXPECT_NEAR(line.row_at(static_cast<float>(x)), belt(x), 0.6F) << x;
  // Level, the same feet give the lowest of them, 8 rows off at the other end.
  BeltFloor level;
  ASSERT_TRUE(level.configure(kWidth, 0.0F).is_ok());
  for (int x0 = 200; x0 >= 100; x0 -= 4) {
    const int bottom = static_cast<int>(std::floor(belt(x0 + 10) + 0.5F));
    m.draw(x0 + 9, 3, bottom);
    level.observe(m.bits, {bottom - 2, bottom + 1}, 0.0F);
  }
  EXPECT_GT(level.line().row_at(210.0F) - belt(210), 7.0F);
}

// The floor's cost and the sole band's discount, column by column, against
// a count of the pixels themselves; the leg stage counts the same.
TEST(PoseCost, FloorAndSoleBandFollowASlantedLine) {
  const BodyModel model = test_model(Facing::kRight);
  SilhouetteCanvas canvas(model);
  ASSERT_TRUE(canvas.ok());
  BodyPose pose;
  pose.rotation_rad[index_of(BodySegment::kRightThigh)] = 25 * kRad;
  pose.rotation_rad[index_of(BodySegment::kLeftThigh)] = -20 * kRad;
  pose.rotation_rad[index_of(BodySegment::kLeftShank)] = -30 * kRad;
  const ConstGrayView whole = canvas.draw(pose);
  std::vector<std::uint8_t> seen(whole.data, whole.data + kWidth * kHeight);
  std::vector<std::uint8_t> model_px = seen;  // the true pose's own pixels
  PoseCost cost;
  ASSERT_TRUE(cost.configure(kWidth, kHeight).is_ok());
  cost.set_model(model);
  cost.set_silhouette(whole);
  const SilhouetteStats stats = cost.silhouette_stats();
  const FloorLine line{static_cast<float>(stats.rows.last - 3), 0.06F, stats.centroid_x};
  constexpr int kBand = 3;
  constexpr std::uint32_t kWeight = 2;
  cost.set_floor(line, kWeight, kBand);
  // The segmentation lost every pixel in the band.
  for (int x = 0; x < kWidth; ++x) {
    const int f = cost.floor_row_at(x);
    ASSERT_GE(f, 0);
    EXPECT_EQ(f, static_cast<int>(line.row_at(static_cast<float>(x)) + 0.5F)) << x;
    for (int y = std::max(0, f - kBand + 1); y <= f; ++y)
      seen[y * kWidth + x] = 0;
  }
  cost.set_silhouette(ConstGrayView{seen.data(), kWidth, kHeight, kWidth});
  // Expected: model pixels below the line cost 1 + the weight (the silhouette
  // keeps those), model pixels lost in the band nothing.
  std::uint32_t below = 0, lost_in_band = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (model_px[y * kWidth + x] == 0) continue;
      const int f = cost.floor_row_at(x);
      if (y > f) ++below;
      if (y <= f && y > f - kBand) ++lost_in_band;
    }
  ASSERT_GT(below, 10U);
  ASSERT_GT(lost_in_band, 10U);
  EXPECT_EQ(cost.full_mismatch(pose), kWeight * below);
  // Without the band the lost pixels cost; without the floor, the pixels below do not.
  cost.set_floor(line, kWeight, 0);
  EXPECT_EQ(cost.full_mismatch(pose), kWeight * below + lost_in_band);
  cost.set_floor(FloorLine{}, 0, kBand);
  EXPECT_EQ(cost.full_mismatch(pose), lost_in_band);
  // The leg stage.
  cost.set_floor(line, kWeight, kBand);
  for (int chain = 0; chain < 2; ++chain) {
    BodyPose moved = pose;
    moved.rotation_rad[index_of(kLegChain[chain][2])] += 0.4F;
    const std::uint32_t expected = cost.full_mismatch(moved);
    for (int first_moving : {0, 2}) {
      cost.begin_leg_stage(pose, chain, first_moving);
      EXPECT_EQ(cost.leg_mismatch(pose), kWeight * below) << chain << " " << first_moving;
      EXPECT_EQ(cost.leg_mismatch(moved), expected) << chain << " " << first_moving;
    }
  }
}

}  // namespace
}  // namespace stridecam
