#include "algo/gait/fixed_lag_smoother.hpp"

#include "algo/gait/live_angle_smoother.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "algo/gait/series_smoother.hpp"
#include "algo/gait/smoothing_spline.hpp"
#include "tests/support/allocation_guard.hpp"

namespace stridecam {
namespace {

std::vector<double> noisy_running_signal(std::size_t n, double fps, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 2.0);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fps;
    y[i] = 35 * std::sin(2 * std::numbers::pi * 1.43 * t) +
           12 * std::sin(2 * std::numbers::pi * 2.86 * t + 1) + noise(rng);
  }
  return y;
}

TEST(FixedLagSmoother, ConvergesToTheOfflineSplineAsTheLagGrows) {
  const double fps = 120, cutoff = 12;
  const std::size_t n = 720;
  const auto y = noisy_running_signal(n, fps, 11);
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i)
    t[i] = static_cast<double>(i) / fps;
  SmoothingSpline offline;
  ASSERT_TRUE(offline.fit(t, y, spline_lambda_for_cutoff(cutoff, 1 / fps)).is_ok());
  double previous_error = INFINITY;
  for (int lag : {0, 4, 8, 16, 32, 64}) {
    FixedLagSmoother live;
    ASSERT_TRUE(live.configure({fps, cutoff, lag, 24}).is_ok());
    double max_error = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const SmoothedSample out = live.push(true, y[k]);
      if (k < static_cast<std::size_t>(lag)) {
        EXPECT_FALSE(out.valid);
        continue;
      }
      ASSERT_TRUE(out.valid);
      const std::size_t target = k - static_cast<std::size_t>(lag);
      if (target < 100 || target > n - 100) continue;  // the spline's ends are free
      max_error = std::max(max_error, std::abs(out.value - offline.value_at_knot(target)));
    }
    EXPECT_LT(max_error, previous_error) << "lag " << lag;
    previous_error = max_error;
    if (lag == 32) {
      EXPECT_LT(max_error, 0.05);
    }
    if (lag == 64) {
      EXPECT_LT(max_error, 1e-3);
    }
  }
}

TEST(FixedLagSmoother, BridgesShortGapsEndsTracksAtLongOnes) {
  const double fps = 120;
  FixedLagSmoother live;
  ASSERT_TRUE(live.configure({fps, 12, 10, 12}).is_ok());
  std::vector<SmoothedSample> out;
  auto truth = [&](int i) { return 30 * std::sin(2 * std::numbers::pi * 1.4 * i / fps); };
  for (int i = 0; i < 400; ++i) {
    const bool valid = !(i >= 100 && i < 106) && !(i >= 200 && i < 260);
    out.push_back(live.push(valid, valid ? truth(i) : 1e9));
  }
  // out[k] is sample k - 10.
  for (int i = 100; i < 106; ++i) {
    ASSERT_TRUE(out[static_cast<std::size_t>(i + 10)].valid) << i;
    EXPECT_NEAR(out[static_cast<std::size_t>(i + 10)].value, truth(i), 0.5) << i;
  }
  for (int i = 200; i < 260; ++i)
    EXPECT_FALSE(out[static_cast<std::size_t>(i + 10)].valid) << i;
  EXPECT_TRUE(out[199 + 10].valid);  // the last sample before the loss is still smoothed
  EXPECT_TRUE(out[270 + 10].valid);
  EXPECT_NEAR(out[300 + 10].value, truth(300), 0.5);
}

TEST(FixedLagSmoother, PushAllocatesNothing) {
  FixedLagSmoother live;
  ASSERT_TRUE(live.configure({120, 12, FixedLagSmoother::kMaxLag, 24}).is_ok());
  double sum = 0;
  testing::AllocationGuard guard;
  for (int i = 0; i < 2000; ++i)
    sum += live.push(i % 97 > 3, std::sin(i * 0.05)).value;
  EXPECT_EQ(guard.allocations(), 0U);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(FixedLagSmoother, RejectsImpossibleConfigurations) {
  FixedLagSmoother live;
  EXPECT_FALSE(live.configure({120, 12, FixedLagSmoother::kMaxLag + 1, 24}).is_ok());
  EXPECT_FALSE(live.configure({0, 12, 4, 24}).is_ok());
  EXPECT_FALSE(live.configure({120, -1, 4, 24}).is_ok());
}

TEST(LiveAngleSmoother, AllEightAnglesLagByTheMeasuredLatencyWithoutAllocating) {
  LiveAngleSmoother live;
  ASSERT_TRUE(live.configure(120).is_ok());
  EXPECT_EQ(live.lag_frames(), 9);  // 75 ms at 120 fps
  // Joints inside the range of motion (the smoother's last guard refuses
  // others): the right knee flexed 40, the left shank horizontal ahead with
  // its foot near +180 (toe up), crossing the wrap.
  auto truth = [](int i) {
    SegmentAngles a;
    const double t = i / 120.0;
    a.trunk_deg = 5;
    a.thigh_deg[kRight] = static_cast<float>(30 * std::sin(2 * std::numbers::pi * 1.4 * t));
    a.shank_deg[kRight] = a.thigh_deg[kRight] - 40;
    a.foot_deg[kRight] = a.shank_deg[kRight] + 90;
    a.thigh_deg[kLeft] = 110;
    a.shank_deg[kLeft] = 90;
    a.foot_deg[kLeft] = static_cast<float>(178 + 6 * std::sin(2 * std::numbers::pi * 1.4 * t));
    return a;
  };
  double worst = 0;
  testing::AllocationGuard guard;
  for (int i = 0; i < 600; ++i) {
    SegmentAngles in = truth(i);
    if (in.foot_deg[kLeft] > 180) in.foot_deg[kLeft] -= 360;  // wrapped as (-180, 180]
    const LiveSmoothedFrame out = live.push(i % 50 != 7, in);
    if (i < 9) {
      EXPECT_FALSE(out.valid);
      continue;
    }
    ASSERT_TRUE(out.valid) << i;
    EXPECT_EQ(out.frame, i - 9);
    if (out.frame < 60) continue;
    const SegmentAngles t = truth(static_cast<int>(out.frame));
    // Wrapped back to (-180, 180] on the way out, and equal to the truth there.
    EXPECT_GT(out.angles.foot_deg[kLeft], -180.0F);
    EXPECT_LE(out.angles.foot_deg[kLeft], 180.0F);
    const double foot_error =
        std::remainder(double{out.angles.foot_deg[kLeft]} - t.foot_deg[kLeft], 360.0);
    worst = std::max({worst, std::abs(double{out.angles.thigh_deg[kRight]} - t.thigh_deg[kRight]),
                      std::abs(foot_error), std::abs(double{out.angles.trunk_deg} - 5.0)});
  }
  EXPECT_EQ(guard.allocations(), 0U);
  EXPECT_EQ(live.out_of_range_frames(), 0);
  EXPECT_LT(worst, 0.5);  // continuous through the +-180 wrap, 10 Hz keeps 1.4 Hz intact
}

// A smoothed frame whose joints leave the range of motion is refused, not
// clamped: a knee bent backwards 30 degrees comes out invalid and counted.
TEST(LiveAngleSmoother, RefusesFramesWithImpossibleJoints) {
  LiveAngleSmoother live;
  ASSERT_TRUE(live.configure(120).is_ok());
  SegmentAngles backward;
  backward.thigh_deg[kRight] = 10;
  backward.shank_deg[kRight] = 40;  // knee = thigh - shank = -30
  backward.foot_deg[kRight] = 130;
  backward.foot_deg[kLeft] = 90;
  int valid = 0;
  for (int i = 0; i < 60; ++i)
    valid += live.push(true, backward).valid ? 1 : 0;
  EXPECT_EQ(valid, 0);
  EXPECT_EQ(live.out_of_range_frames(), 60 - live.lag_frames());
}

}  // namespace
}  // namespace stridecam
