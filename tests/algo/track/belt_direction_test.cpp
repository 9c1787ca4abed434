#include "algo/track/belt_direction.hpp"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace stridecam {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr int kBelt = 100;  // the belt's row

// A frame with a foot `length` px long whose heel is at `heel_x`, its sole on
// row `sole_y`, three rows tall, plus a leg above it.
struct Frame {
  std::vector<std::uint64_t> words =
      std::vector<std::uint64_t>(BitMaskView::words_for(kWidth, kHeight));
  BitMaskView mask = BitMaskView::over(words, kWidth, kHeight);
  RowRange rows;

  Frame(float heel_x, int sole_y, int length = 12) {
    const auto x0 = static_cast<int>(heel_x + 0.5F);
    for (int y = sole_y - 2; y <= sole_y; ++y)
      for (int x = x0; x < x0 + length; ++x)
        mask.set(x, y, true);
    for (int y = 40; y < sole_y - 2; ++y)
      for (int x = x0; x < x0 + 4; ++x)
        mask.set(x, y, true);
    rows = {40, sole_y + 1};
  }
};

// Stances of `frames` frames, the foot carried by `step_px` a frame, with a
// flight (the foot 10 rows up) between them and each landing `stride_px` further on.
std::optional<Facing> run(BeltDirection& belt, float step_px, float stride_px, int stances,
                          int frames) {
  float heel = 70.0F;
  for (int s = 0; s < stances; ++s) {
    for (int f = 0; f < frames; ++f) {
      const Frame frame(heel, kBelt);
      belt.observe(frame.mask, frame.rows, kBelt);
      heel += step_px;
    }
    const Frame flight(heel, kBelt - 10);
    belt.observe(flight.mask, flight.rows, kBelt);
    heel += stride_px;
  }
  return belt.facing();
}

TEST(BeltDirection, AStanceFootCarriedLeftMeansTheRunnerFacesRight) {
  BeltDirection belt;
  belt.configure(6.0F, 20.0F, 10);
  // Each landing is further right than the last foot left the belt: the
  // runner's stride, which the step limit keeps out of the belt's travel.
  EXPECT_EQ(run(belt, -1.5F, 40.0F, 3, 12), Facing::kRight);
  EXPECT_LT(belt.travel_px(), -20.0F);
}

TEST(BeltDirection, AStanceFootCarriedRightMeansTheRunnerFacesLeft) {
  BeltDirection belt;
  belt.configure(6.0F, 20.0F, 10);
  EXPECT_EQ(run(belt, 1.5F, -40.0F, 3, 12), Facing::kLeft);
}

TEST(BeltDirection, UndecidedUntilTheFootHasTravelledFarEnough) {
  BeltDirection belt;
  belt.configure(6.0F, 20.0F, 10);
  EXPECT_EQ(run(belt, -1.5F, 40.0F, 1, 8), std::nullopt);  // 10.5 px in 7 steps
  belt.reset();
  EXPECT_EQ(belt.steps(), 0);
}

TEST(BeltDirection, AFootOffTheBeltIsNoEvidence) {
  BeltDirection belt;
  belt.configure(6.0F, 20.0F, 10);
  float heel = 70.0F;
  for (int f = 0; f < 40; ++f) {
    const Frame swing(heel, kBelt - 6);  // 6 rows above the belt
    belt.observe(swing.mask, swing.rows, kBelt);
    heel -= 1.5F;
  }
  EXPECT_EQ(belt.steps(), 0);
  EXPECT_EQ(belt.facing(), std::nullopt);
}

// Strides of tracked ankles: the stance ankle (the lower one) carried by
// `step_px` a frame while the swing ankle, higher, moves forwards fast; then
// they exchange (the swing foot lands `stride_px` ahead).
void run_ankles(BeltDirection& belt, float step_px, float stride_px, int stances, int frames) {
  Point2f stance{80.0F, 100.0F}, swing{70.0F, 90.0F};
  for (int s = 0; s < stances; ++s) {
    for (int f = 0; f < frames; ++f) {
      if (s % 2 == 0)
        belt.observe_ankles(stance, swing);
      else
        belt.observe_ankles(swing, stance);
      stance.x += step_px;
      swing.x -= 3.0F * step_px;
    }
    swing = {stance.x + stride_px, stance.y};
    stance.y -= 10.0F;
    std::swap(stance, swing);
  }
}

TEST(BeltDirection, TheTrackedStanceAnkleShowsTheBeltWhereTheRowsDoNot) {
  for (const float step : {-1.5F, 1.5F}) {
    BeltDirection belt;
    belt.configure(6.0F, 20.0F, 10);
    run_ankles(belt, step, -12.0F * step, 4, 12);
    EXPECT_EQ(belt.steps(), 0) << "no silhouette was observed";
    // Each stance's 11 steps are summed; the exchange of the lower ankle is not a step.
    EXPECT_EQ(belt.ankle_steps(), 44);
    EXPECT_FLOAT_EQ(belt.ankle_travel_px(), 44 * step);
    EXPECT_EQ(belt.facing(), step < 0 ? Facing::kRight : Facing::kLeft);
  }
}

TEST(BeltDirection, TheSilhouettesRowsDecideBeforeTheAnkles) {
  BeltDirection belt;
  belt.configure(6.0F, 20.0F, 10);
  run_ankles(belt, 1.5F, -18.0F, 4, 12);  // the ankles say left
  EXPECT_EQ(belt.facing(), Facing::kLeft);
  EXPECT_EQ(run(belt, -1.5F, 40.0F, 3, 12), Facing::kRight);  // the rows say right
}

TEST(BeltDirection, AFrameWithoutAPoseBreaksTheAnklesSteps) {
  BeltDirection belt;
  belt.configure(6.0F, 20.0F, 10);
  belt.observe_ankles({80, 100}, {70, 90});
  belt.no_pose();
  belt.observe_ankles({78, 100}, {74, 90});
  EXPECT_EQ(belt.ankle_steps(), 0);
  belt.observe_ankles({76, 100}, {78, 90});
  EXPECT_EQ(belt.ankle_steps(), 1);
  EXPECT_FLOAT_EQ(belt.ankle_travel_px(), -2.0F);
}

}  // namespace
}  // namespace stridecam
