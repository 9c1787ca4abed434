#include "algo/gait/far_leg_repair.hpp"
#include "algo/gait/live_far_leg_repair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "tests/support/allocation_guard.hpp"

namespace stridecam {
namespace {

constexpr double kFps = 120;
constexpr int kPeriod = 84;  // 0.7 s a stride
constexpr int kHalf = kPeriod / 2;

// One leg's segment angles at `phase` (0..1 of the stride): a thigh swinging
// ±25°, a knee bending 5-75° and an ankle within ±15°, each with its own phase.
void leg_at(double phase, SegmentAngles& a, int side) {
  const double w = 2 * std::numbers::pi * phase;
  const double knee = 40 + 35 * std::sin(w + 1.2), ankle = 15 * std::sin(w - 0.7);
  a.thigh_deg[side] = static_cast<float>(10 + 25 * std::sin(w) + 5 * std::sin(2 * w + 0.5));
  a.shank_deg[side] = static_cast<float>(a.thigh_deg[side] - knee);
  a.foot_deg[side] = static_cast<float>(a.shank_deg[side] + 90 + ankle);
}

// A symmetric runner facing right: the left (far) leg half a stride behind
// the right, each frame off by up to ±1° of tracking noise.
std::vector<SegmentAngles> runner(int frames) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(-1.0F, 1.0F);
  std::vector<SegmentAngles> out(static_cast<std::size_t>(frames));
  for (int t = 0; t < frames; ++t) {
    SegmentAngles& a = out[static_cast<std::size_t>(t)];
    a.trunk_deg = 8;
    leg_at(static_cast<double>(t) / kPeriod, a, kRight);
    leg_at(static_cast<double>(t) / kPeriod + 0.5, a, kLeft);
    for (int c = 2; c < kSegmentAngleChannels; ++c)
      segment_angle(a, c) += noise(random);
  }
  return out;
}

SegmentAngles with_legs_exchanged(SegmentAngles s) {
  for (float* pair : {s.thigh_deg, s.shank_deg, s.foot_deg})
    std::swap(pair[kRight], pair[kLeft]);
  return s;
}

bool lost_phase(int t) {  // where the far shank is lost in every stride
  const int p = t % kPeriod;
  return p >= 25 && p < 45;
}

TEST(FarLegRepair, FindsTheStridePeriod) {
  const std::vector<SegmentAngles> a = runner(20 * kPeriod);
  const std::vector<std::uint8_t> valid(a.size(), 1);
  const std::optional<int> period = stride_period_frames(a, valid, kFps);
  ASSERT_TRUE(period.has_value());
  EXPECT_NEAR(*period, kPeriod, 1);
}

TEST(FarLegRepair, TheFarShankLostInEveryStrideComesBackFromTheNearLeg) {
  const std::vector<SegmentAngles> truth = runner(20 * kPeriod);
  std::vector<SegmentAngles> a = truth;
  int lost = 0;
  for (int t = 0; t < static_cast<int>(a.size()); ++t) {
    if (!lost_phase(t)) continue;
    a[static_cast<std::size_t>(t)].shank_deg[kLeft] += 60;
    ++lost;
  }
  const std::vector<std::uint8_t> valid(a.size(), 1);
  std::vector<std::uint8_t> marks(a.size());
  auto r = repair_far_leg(a, valid, kRight, kFps, {}, marks);
  ASSERT_TRUE(r.is_ok());
  EXPECT_NEAR(r->period_frames, kPeriod, 1);
  // Every lost frame but those within half a stride of either end.
  EXPECT_GE(r->repaired_frames, lost - 2 * 20);
  EXPECT_LE(r->repaired_frames, lost);
  for (std::size_t t = kHalf; t + kHalf < a.size(); ++t) {
    EXPECT_NEAR(a[t].shank_deg[kLeft], truth[t].shank_deg[kLeft], 3.0F) << "frame " << t;
    EXPECT_EQ(marks[t] != 0, lost_phase(static_cast<int>(t))) << "frame " << t;
    // The near leg, the far thigh and foot are left as tracked.
    EXPECT_EQ(a[t].shank_deg[kRight], truth[t].shank_deg[kRight]);
    EXPECT_EQ(a[t].thigh_deg[kLeft], truth[t].thigh_deg[kLeft]);
    EXPECT_EQ(a[t].foot_deg[kLeft], truth[t].foot_deg[kLeft]);
  }
}

TEST(FarLegRepair, FacingLeftTheRightLegIsTheFarOne) {
  std::vector<SegmentAngles> a = runner(20 * kPeriod);
  for (SegmentAngles& s : a)
    s = with_legs_exchanged(s);
  const std::vector<SegmentAngles> truth = a;
  const std::size_t t = 10 * kPeriod + 30;
  a[t].foot_deg[kRight] += 70;
  a[t + 1].foot_deg[kLeft] += 70;  // the near foot: never changed
  const std::vector<std::uint8_t> valid(a.size(), 1);
  auto r = repair_far_leg(a, valid, kLeft, kFps);
  ASSERT_TRUE(r.is_ok());
  EXPECT_EQ(r->repaired_frames, 1);
  EXPECT_NEAR(a[t].foot_deg[kRight], truth[t].foot_deg[kRight], 3.0F);
  EXPECT_EQ(a[t + 1].foot_deg[kLeft], truth[t + 1].foot_deg[kLeft] + 70);
}

TEST(FarLegRepair, NoPredictionWhereTheNearLegDisagreesWithItselfAStrideApart) {
  std::vector<SegmentAngles> a = runner(20 * kPeriod);
  const std::size_t t = 10 * kPeriod + 30;
  a[t].thigh_deg[kLeft] += 60;
  a[t - kHalf].thigh_deg[kRight] += 45;  // the near thigh a stride apart: 45° off
  const float lost = a[t].thigh_deg[kLeft];
  const std::vector<std::uint8_t> valid(a.size(), 1);
  auto r = repair_far_leg(a, valid, kRight, kFps);
  ASSERT_TRUE(r.is_ok());
  EXPECT_EQ(a[t].thigh_deg[kLeft], lost);
}

TEST(FarLegRepair, InvalidFramesAreNeitherChangedNorUsed) {
  const std::vector<SegmentAngles> truth = runner(20 * kPeriod);
  std::vector<SegmentAngles> a = truth;
  std::vector<std::uint8_t> valid(a.size(), 1);
  const std::size_t t = 10 * kPeriod + 30;
  a[t].shank_deg[kLeft] += 60;
  valid[t] = 0;  // not tracked: left alone
  // Tracked, but the near leg half a stride later was not: the prediction
  // comes from half and one and a half strides before.
  a[t + 5].shank_deg[kLeft] += 60;
  valid[t + 5 + kHalf] = 0;
  // Here half a stride before was not tracked: from half and one and a half
  // strides after.
  const std::size_t late = t + 30;
  a[late].shank_deg[kLeft] += 60;
  valid[late - kHalf] = 0;
  const std::vector<SegmentAngles> given = a;
  auto r = repair_far_leg(a, valid, kRight, kFps);
  ASSERT_TRUE(r.is_ok());
  EXPECT_EQ(a[t].shank_deg[kLeft], given[t].shank_deg[kLeft]);
  EXPECT_NEAR(a[t + 5].shank_deg[kLeft], truth[t + 5].shank_deg[kLeft], 3.0F);
  EXPECT_NEAR(a[late].shank_deg[kLeft], truth[late].shank_deg[kLeft], 3.0F);
  // With one and a half strides after gone too, no prediction at all.
  valid[late + kHalf + kPeriod] = 0;
  a = given;
  ASSERT_TRUE(repair_far_leg(a, valid, kRight, kFps).is_ok());
  EXPECT_EQ(a[late].shank_deg[kLeft], given[late].shank_deg[kLeft]);
}

TEST(FarLegRepair, ARepairThatWouldMakeAnImpossibleKneeIsNotMade) {
  std::vector<SegmentAngles> a = runner(20 * kPeriod);
  const std::size_t t = 10 * kPeriod + 30;
  // The far thigh as predicted from the near leg (so it stays), and a lost
  // far shank whose prediction, from near shanks that agree, would bend that
  // knee 20° backwards (knee = thigh - shank).
  const float thigh = 0.5F * (a[t - kHalf].thigh_deg[kRight] + a[t + kHalf].thigh_deg[kRight]);
  a[t].thigh_deg[kLeft] = thigh;
  a[t - kHalf].shank_deg[kRight] = a[t + kHalf].shank_deg[kRight] = thigh + 20;
  a[t].shank_deg[kLeft] = thigh + 20 + 60;
  const SegmentAngles tracked = a[t];
  const std::vector<std::uint8_t> valid(a.size(), 1);
  std::vector<std::uint8_t> marks(a.size());
  auto r = repair_far_leg(a, valid, kRight, kFps, {}, marks);
  ASSERT_TRUE(r.is_ok());
  EXPECT_EQ(marks[t], 0);
  EXPECT_EQ(a[t].shank_deg[kLeft], tracked.shank_deg[kLeft]);
  EXPECT_EQ(a[t].thigh_deg[kLeft], tracked.thigh_deg[kLeft]);
}

TEST(FarLegRepair, AClipWithoutAStrideIsLeftAlone) {
  std::mt19937 random(3);
  std::normal_distribution<float> step(0.0F, 2.0F);
  std::vector<SegmentAngles> a(2000);
  float walk = 0;
  for (SegmentAngles& s : a) {
    walk += step(random);
    s.thigh_deg[kRight] = walk;
    s.thigh_deg[kLeft] = -walk + step(random) * 20;
    s.shank_deg[kLeft] = 100;  // far from any prediction
  }
  const std::vector<SegmentAngles> before = a;
  const std::vector<std::uint8_t> valid(a.size(), 1);
  auto r = repair_far_leg(a, valid, kRight, kFps);
  ASSERT_TRUE(r.is_ok());
  EXPECT_EQ(r->period_frames, 0);
  EXPECT_EQ(r->repaired_frames, 0);
  EXPECT_EQ(a[1000].shank_deg[kLeft], before[1000].shank_deg[kLeft]);
}

TEST(FarLegRepair, MismatchedSizesAreAnError) {
  std::vector<SegmentAngles> a(100);
  const std::vector<std::uint8_t> valid(99, 1);
  EXPECT_FALSE(repair_far_leg(a, valid, kRight, kFps).is_ok());
}

// Live: the same runner frame by frame, strides told as the live detector
// closes them.
TEST(LiveFarLegRepair, NothingChangesBeforeTheFirstStride) {
  std::vector<SegmentAngles> a = runner(4 * kPeriod);
  LiveFarLegRepair live;
  ASSERT_TRUE(live.configure(kFps).is_ok());
  for (std::size_t t = 0; t < a.size(); ++t) {
    a[t].shank_deg[kLeft] += 60;
    const SegmentAngles given = a[t];
    EXPECT_FALSE(live.push(a[t], true, kRight));
    EXPECT_EQ(a[t].shank_deg[kLeft], given.shank_deg[kLeft]);
  }
}

TEST(LiveFarLegRepair, TheLostFarShankComesBackOnceAStrideIsKnown) {
  const std::vector<SegmentAngles> truth = runner(20 * kPeriod);
  std::vector<SegmentAngles> a = truth;
  LiveFarLegRepair live;
  ASSERT_TRUE(live.configure(kFps).is_ok());
  live.add_stride(kPeriod / kFps);
  EXPECT_EQ(live.period_frames(), kPeriod);
  int repaired = 0, lost = 0;
  stridecam::testing::AllocationGuard guard;
  for (std::size_t t = 0; t < a.size(); ++t) {
    const bool is_lost = lost_phase(static_cast<int>(t)) && t >= kHalf + kPeriod;
    if (lost_phase(static_cast<int>(t))) a[t].shank_deg[kLeft] += 60;
    const bool changed = live.push(a[t], true, kRight);
    EXPECT_EQ(changed, is_lost) << "frame " << t;
    if (t < kHalf + kPeriod) continue;
    lost += is_lost;
    repaired += changed;
    EXPECT_NEAR(a[t].shank_deg[kLeft], truth[t].shank_deg[kLeft], 3.0F) << "frame " << t;
    EXPECT_EQ(a[t].shank_deg[kRight], truth[t].shank_deg[kRight]);
  }
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_GT(lost, 300);
  EXPECT_EQ(repaired, lost);
}

TEST(LiveFarLegRepair, ThePeriodIsTheMedianOfTheLastThreeStrides) {
  LiveFarLegRepair live;
  ASSERT_TRUE(live.configure(kFps).is_ok());
  live.add_stride(5.0);  // no stride: a tracking gap
  EXPECT_EQ(live.period_frames(), 0);
  live.add_stride(0.7);
  live.add_stride(0.7);
  live.add_stride(1.9);
  EXPECT_EQ(live.period_frames(), 84);
  live.add_stride(0.8);  // the oldest 0.7 goes
  EXPECT_EQ(live.period_frames(), 96);
  live.reset();
  EXPECT_EQ(live.period_frames(), 0);
}

TEST(LiveFarLegRepair, AFrameNotTrackedIsNeitherChangedNorUsed) {
  std::vector<SegmentAngles> a = runner(6 * kPeriod);
  LiveFarLegRepair live;
  ASSERT_TRUE(live.configure(kFps).is_ok());
  live.add_stride(kPeriod / kFps);
  const std::size_t t = 4 * kPeriod + 30;
  for (std::size_t f = 0; f < a.size(); ++f) {
    if (f == t || f == t + 1) a[f].shank_deg[kLeft] += 60;
    // The near leg half a stride before t + 1 was not tracked.
    const bool valid = f != t && f != t + 1 - kHalf;
    const SegmentAngles given = a[f];
    live.push(a[f], valid, kRight);
    if (f == t || f == t + 1) {
      EXPECT_EQ(a[f].shank_deg[kLeft], given.shank_deg[kLeft]) << f;
    }
  }
}

TEST(LiveFarLegRepair, ABadConfigurationIsRefused) {
  LiveFarLegRepair live;
  EXPECT_FALSE(live.configure(0).is_ok());
  FarLegRepairConfig c;
  c.max_period_s = c.min_period_s;
  EXPECT_FALSE(live.configure(kFps, c).is_ok());
}

}  // namespace
}  // namespace stridecam
