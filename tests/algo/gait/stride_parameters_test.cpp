#include "algo/gait/stride_parameters.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace stridecam {
namespace {

// Alternating steps: right strikes at 0, 0.7, 1.4 ...; left half a stride later.
std::vector<GaitEvent> regular_running(int strides, double stride_s, double contact_s) {
  std::vector<GaitEvent> e;
  for (int k = 0; k < strides; ++k) {
    for (int side = 0; side < 2; ++side) {
      const double strike = k * stride_s + side * stride_s / 2;
      e.push_back({static_cast<Side>(side), GaitEventType::kFootStrike, strike, 0});
      e.push_back({static_cast<Side>(side), GaitEventType::kToeOff, strike + contact_s, 0});
    }
  }
  std::sort(e.begin(), e.end(), [](auto& a, auto& b) { return a.time_s < b.time_s; });
  return e;
}

TEST(StrideParameters, RegularRunningGivesTheConstructedNumbers) {
  const auto events = regular_running(10, 0.7, 0.23);
  const auto strides = strides_from_events(events, 3.5);
  // Right: 9 complete strides (the 10th lacks a next strike); left: 9.
  ASSERT_EQ(strides.size(), 18U);
  const GaitParameters p = summarize_strides(strides, std::nullopt);
  EXPECT_EQ(p.strides, 18);
  EXPECT_NEAR(p.stride_frequency_hz.mean, 1 / 0.7, 1e-9);
  EXPECT_NEAR(p.cadence_spm.mean, 120 / 0.7, 1e-9);
  EXPECT_NEAR(p.contact_time_s.mean, 0.23, 1e-9);
  EXPECT_NEAR(p.flight_time_s.mean, 0.35 - 0.23, 1e-9);
  EXPECT_NEAR(p.duty_factor.mean, 0.23 / 0.7, 1e-9);
  EXPECT_NEAR(p.stride_length_m.mean, 3.5 * 0.7, 1e-9);
  EXPECT_NEAR(p.step_length_m.mean, 3.5 * 0.35, 1e-9);
  EXPECT_NEAR(p.contact_time_s.sd, 0, 1e-12);
  // Consistency: stride length = v / f, step = stride / 2.
  EXPECT_NEAR(p.stride_length_m.mean, 3.5 / p.stride_frequency_hz.mean, 1e-9);
  EXPECT_NEAR(p.step_length_m.mean, p.stride_length_m.mean / 2, 1e-9);
  const GaitParameters right = summarize_strides(strides, kRight);
  EXPECT_EQ(right.strides, 9);
}

TEST(StrideParameters, StrideAngleIsTheFlightParabola) {
  // h = g t^2 / 8: 0.12 s of flight rises 17.65 mm.
  EXPECT_NEAR(flight_parabola_height_m(0.12), 9.80665 * 0.0144 / 8, 1e-12);
  // atan(4 h / L): with L = 1.225 m, 3.30 degrees.
  const double h = flight_parabola_height_m(0.12);
  EXPECT_NEAR(stride_angle_deg(0.12, 1.225), std::atan(4 * h / 1.225) * 180 / M_PI, 1e-12);
  EXPECT_NEAR(stride_angle_deg(0.12, 1.225), 3.30, 0.01);
  EXPECT_NEAR(stride_angle_deg(0.0, 1.2), 0.0, 1e-12);
  const auto p =
      summarize_strides(strides_from_events(regular_running(6, 0.7, 0.23), 3.5), std::nullopt);
  EXPECT_NEAR(p.stride_angle_deg.mean, stride_angle_deg(0.12, 1.225), 1e-9);
}

TEST(StrideParameters, NoBeltSpeedMeansNoLengths) {
  const auto strides = strides_from_events(regular_running(5, 0.7, 0.23), std::nullopt);
  ASSERT_FALSE(strides.empty());
  const GaitParameters p = summarize_strides(strides, std::nullopt);
  EXPECT_EQ(p.stride_length_m.n, 0);
  EXPECT_TRUE(std::isnan(p.stride_length_m.mean));
  EXPECT_TRUE(std::isnan(p.stride_angle_deg.mean));
  EXPECT_NEAR(p.contact_time_s.mean, 0.23, 1e-9);
}

TEST(StrideParameters, StridesAcrossAMissingStrikeAreDropped) {
  auto events = regular_running(10, 0.7, 0.23);
  // Lose the right strike at 2.1 s (a tracking gap): the 1.4 -> 2.8 "stride" is not one.
  std::erase_if(events, [](const GaitEvent& e) {
    return e.side == kRight && e.type == GaitEventType::kFootStrike &&
           std::abs(e.time_s - 2.1) < 1e-9;
  });
  const auto strides = strides_from_events(events, 3.5);
  for (const Stride& s : strides)
    EXPECT_NEAR(s.stride_time_s, 0.7, 1e-9);
  // Right loses the strides from 1.4 (spans the gap) and 2.1 (gone); left loses
  // the one from 1.75, whose right strike is missing.
  EXPECT_EQ(strides.size(), 15U);
}

TEST(StrideParameters, AStrideSplitByAFalseStrikeIsDropped) {
  auto events = regular_running(10, 0.7, 0.23);
  // A right foot brushing the belt in its swing at 2.5 s (strike 2.1, toe-off
  // 2.33, left strike 2.45): 2.1 -> 2.5 would be a stride of 0.4 s.
  events.push_back({kRight, GaitEventType::kFootStrike, 2.5, 0});
  events.push_back({kRight, GaitEventType::kToeOff, 2.58, 0});
  std::sort(events.begin(), events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  const auto strides = strides_from_events(events, 3.5);
  ASSERT_FALSE(strides.empty());
  for (const Stride& s : strides)
    EXPECT_NEAR(s.stride_time_s, 0.7, 1e-9);
  const GaitParameters p = summarize_strides(strides, std::nullopt);
  EXPECT_NEAR(p.stride_frequency_hz.mean, 1 / 0.7, 1e-9);
}

TEST(StrideParameters, TooFewEventsGiveNoStride) {
  std::vector<GaitEvent> e = {{kRight, GaitEventType::kFootStrike, 0.1, 0},
                              {kRight, GaitEventType::kToeOff, 0.33, 0}};
  EXPECT_TRUE(strides_from_events(e, 3.5).empty());
  const GaitParameters p = summarize_strides({}, std::nullopt);
  EXPECT_EQ(p.strides, 0);
  EXPECT_TRUE(std::isnan(p.contact_time_s.mean));
}

// A runner passing by: right strike 0.10, toe-off 0.33, left strike 0.45,
// left toe-off 0.68, then out of view: one whole step, no complete stride.
TEST(StrideParameters, StepsWithoutACompleteStrideGiveTheirTiming) {
  const std::vector<GaitEvent> e = {{kRight, GaitEventType::kFootStrike, 0.10, 0},
                                    {kRight, GaitEventType::kToeOff, 0.33, 0},
                                    {kLeft, GaitEventType::kFootStrike, 0.45, 0},
                                    {kLeft, GaitEventType::kToeOff, 0.68, 0}};
  EXPECT_TRUE(strides_from_events(e, 3.5).empty());
  const auto steps = steps_from_events(e, 3.5);
  ASSERT_EQ(steps.size(), 1U);
  EXPECT_EQ(steps[0].side, kRight);
  EXPECT_NEAR(steps[0].contact_time_s, 0.23, 1e-12);
  EXPECT_NEAR(steps[0].flight_time_s, 0.12, 1e-12);
  EXPECT_NEAR(steps[0].step_time_s, 0.35, 1e-12);
  EXPECT_NEAR(steps[0].stride_time_s, 0.70, 1e-12);  // taken as two steps
  EXPECT_TRUE(std::isnan(steps[0].next_strike_s));
  EXPECT_NEAR(steps[0].step_length_m, 3.5 * 0.35, 1e-12);
  const GaitParameters p = summarize_strides(steps, std::nullopt);
  EXPECT_NEAR(p.cadence_spm.mean, 60.0 / 0.35, 1e-9);
  EXPECT_NEAR(p.duty_factor.mean, 0.23 / 0.70, 1e-9);
  // Regular running: a step from every strike that has its toe-off and the
  // other foot's strike after it; a step across a lost strike is dropped.
  auto running = regular_running(4, 0.7, 0.23);
  EXPECT_EQ(steps_from_events(running, std::nullopt).size(), 7U);
  std::erase_if(running, [](const GaitEvent& g) {
    return g.side == kLeft && g.type == GaitEventType::kFootStrike &&
           std::abs(g.time_s - 1.05) < 1e-9;
  });
  for (const Stride& st : steps_from_events(running, std::nullopt))
    EXPECT_NEAR(st.step_time_s, 0.35, 1e-9);
}

}  // namespace
}  // namespace stridecam
