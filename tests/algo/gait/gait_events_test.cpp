// The event detector and the belt line on constructed foot trajectories
// whose contact times are known exactly.
#include "algo/gait/gait_events.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "algo/gait/belt_line.hpp"
#include "algo/gait/belt_slope.hpp"
#include "algo/gait/belt_speed.hpp"

namespace stridecam {
namespace {

// A foot that lands at `strike_s` and lifts at `off_s` every `stride_s`,
// moving linearly through the threshold height `thr` (clearance in mm).
std::vector<double> foot(double fps, double seconds, double phase_s, double stride_s,
                         double contact_s, double speed_mm_per_s) {
  std::vector<double> c;
  for (int f = 0; f < static_cast<int>(seconds * fps); ++f) {
    const double t = std::fmod(f / fps - phase_s + 10 * stride_s, stride_s);
    const double to_strike = stride_s - t;  // time until the next strike
    const double since_off = t - contact_s;
    c.push_back(t < contact_s ? 0.0 : speed_mm_per_s * std::min(to_strike, since_off));
  }
  return c;
}

GaitEventOptions opts(double fps) {
  GaitEventOptions o;
  o.fps = fps;
  o.contact_threshold = 10;
  return o;
}

TEST(GaitEvents, ThresholdCrossingsAreInterpolatedBetweenFrames) {
  const double fps = 120, stride = 0.7, contact = 0.23, v = 500;  // 10 mm = 20 ms from contact
  const auto right = foot(fps, 5, 0.3037, stride, contact, v);
  const auto left = foot(fps, 5, 0.3037 + stride / 2, stride, contact, v);
  auto events = detect_gait_events(right, left, opts(fps));
  ASSERT_TRUE(events.is_ok());
  int strikes = 0, offs = 0;
  for (const GaitEvent& e : events.value()) {
    const double phase = e.side == kRight ? 0.3037 : 0.3037 + stride / 2;
    const double t = std::fmod(e.time_s - phase + 10 * stride, stride);
    if (e.type == GaitEventType::kFootStrike) {
      EXPECT_NEAR(stride - t, 0.02, 1e-6) << e.time_s;  // crosses 10 mm, 20 ms before contact
      ++strikes;
    } else {
      EXPECT_NEAR(t - contact, 0.02, 1e-6) << e.time_s;
      ++offs;
    }
    EXPECT_DOUBLE_EQ(e.frame, e.time_s * fps);
  }
  EXPECT_GE(strikes, 12);
  EXPECT_GE(offs, 12);
  for (std::size_t i = 1; i < events->size(); ++i)
    EXPECT_LE(events.value()[i - 1].time_s, events.value()[i].time_s);
}

TEST(GaitEvents, ContactsCutByTheClipOrATrackingGapGiveNoEvent) {
  const double fps = 120;
  // On the belt from the first frame; a gap of NaN in the middle of a swing.
  std::vector<double> c(300, 50.0);
  for (int f = 0; f < 30; ++f)
    c[static_cast<std::size_t>(f)] = 0;  // stance from before the clip starts
  for (int f = 100; f < 130; ++f)
    c[static_cast<std::size_t>(f)] = NAN;  // lost: the strike at 110 is not seen
  for (int f = 110; f < 140; ++f)
    if (f >= 130) c[static_cast<std::size_t>(f)] = 0;
  for (int f = 200; f < 300; ++f)
    c[static_cast<std::size_t>(f)] = 0;  // stance until the end
  std::vector<double> none(300, 50.0);
  auto events = detect_gait_events(c, none, opts(fps));
  ASSERT_TRUE(events.is_ok());
  // Only: toe-off at ~30, toe-off at ~140, strike at ~200.
  ASSERT_EQ(events->size(), 3U);
  EXPECT_EQ(events.value()[0].type, GaitEventType::kToeOff);
  EXPECT_NEAR(events.value()[0].frame, 29.2, 1e-9);  // 0 -> 50 mm crosses 10 at 0.2
  EXPECT_EQ(events.value()[1].type, GaitEventType::kToeOff);
  EXPECT_EQ(events.value()[2].type, GaitEventType::kFootStrike);
  EXPECT_NEAR(events.value()[2].frame, 199.8, 1e-9);
}

TEST(GaitEvents, BriefDipsAndFlickersAreNotEvents) {
  const double fps = 100;
  std::vector<double> c(200, 40.0);
  for (int f = 50; f < 53; ++f)
    c[static_cast<std::size_t>(f)] = 5;  // a swinging toe brushing the line for 30 ms
  for (int f = 100; f < 130; ++f)
    c[static_cast<std::size_t>(f)] = (f == 115) ? 12 : 0;  // one noisy frame inside a stance
  auto events = detect_gait_events(c, std::vector<double>(200, 40.0), opts(fps));
  ASSERT_TRUE(events.is_ok());
  ASSERT_EQ(events->size(), 2U);
  EXPECT_NEAR(events.value()[0].frame, 99.75, 1e-9);  // 40 -> 0 crosses 10 at 0.75
  EXPECT_NEAR(events.value()[1].frame, 129.25, 1e-9);
}

TEST(GaitEvents, RejectsAMissingThreshold) {
  std::vector<double> c(10, 1.0);
  GaitEventOptions o;
  EXPECT_FALSE(detect_gait_events(c, c, o).is_ok());
  o.contact_threshold = 1;
  EXPECT_FALSE(detect_gait_events(c, std::vector<double>(9, 1.0), o).is_ok());
}

TEST(GaitEvents, AStanceLiftedBetweenThresholdAndLeaveThresholdStaysOneContact) {
  const double fps = 120, stride = 0.7, contact = 0.23, v = 500;
  auto right = foot(fps, 5, 0.3037, stride, contact, v);
  const auto left = foot(fps, 5, 0.6537, stride, contact, v);
  // Lift every right stance to 14 mm (above the 10 mm threshold) for 20
  // frames in its middle: 2 s of contact, then the wobble, then the rest.
  int lifted = 0;
  for (std::size_t f = 1; f + 1 < right.size(); ++f) {
    const double t = std::fmod(static_cast<double>(f) / fps - 0.3037 + 10 * stride, stride);
    if (t > 0.05 && t < 0.05 + 20 / fps) {
      right[f] = 14;
      ++lifted;
    }
  }
  ASSERT_GT(lifted, 100);
  GaitEventOptions o = opts(fps);
  o.min_swing_s = 0.01;  // no merging: only the leave threshold can keep the stance whole
  o.min_contact_s = 0.02;
  const auto split = find_contacts(right, o);
  o.leave_threshold = 15;
  const auto whole = find_contacts(right, o);
  EXPECT_GT(split.size(), whole.size() + 4);
  std::size_t seen = 0;
  for (const ContactInterval& c : whole) {
    if (!c.start_seen || !c.end_seen) continue;
    ++seen;
    // Lifts off where the clearance rises through 15 mm: 30 ms after contact ends.
    EXPECT_NEAR((c.end_frame - c.start_frame) / fps, contact + 0.020 + 0.030, 1.5 / fps);
  }
  EXPECT_GE(seen, 6U);
  // Timed at a toe-off threshold, the lift no longer depends on the leave
  // threshold: 12 mm is 24 ms after contact ends, 18 mm (above a leave
  // threshold of 15) 36 ms; the wobble's rises through 12 mm are not it.
  for (const double toe_off : {12.0, 18.0}) {
    for (const double leave : {15.0, 17.0}) {
      o.leave_threshold = leave;
      o.toe_off_threshold = toe_off;
      std::size_t timed = 0;
      for (const ContactInterval& c : find_contacts(right, o)) {
        if (!c.start_seen || !c.end_seen) continue;
        ++timed;
        EXPECT_NEAR((c.end_frame - c.start_frame) / fps, contact + 0.020 + toe_off / v, 1e-6)
            << toe_off << " " << leave;
      }
      EXPECT_GE(timed, 6U);
    }
  }
  o.toe_off_threshold = 0;
  // A leave threshold below the contact threshold changes nothing.
  o.leave_threshold = 5;
  o.min_swing_s = 0.12;
  o.min_contact_s = 0.08;
  const auto a = detect_gait_events(right, left, o);
  o.leave_threshold = 0;
  const auto b = detect_gait_events(right, left, o);
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t i = 0; i < a->size(); ++i)
    EXPECT_DOUBLE_EQ((*a)[i].time_s, (*b)[i].time_s);
}

TEST(GaitEvents, AStrikeIsTimedWhereTheFootTakesOnTheBeltsMotion) {
  // One contact: the clearance crosses the 10 mm threshold at frame 20.5 and
  // stays at 0 until frame 60. The forward speed (per frame) falls linearly
  // by 1 a frame; the belt carries a stance foot back at 4 a frame.
  const double fps = 120;
  std::vector<double> clearance(100, 50.0);
  for (int f = 0; f < 100; ++f) {
    if (f <= 20) clearance[f] = 15.0 + 10.0 * (20 - f);
    if (f == 21) clearance[f] = 5.0;
    if (f > 21 && f <= 60) clearance[f] = 0;
  }
  auto speed_from = [](double at_20) {
    std::vector<double> v(100);
    for (int f = 0; f < 100; ++f)
      v[f] = std::max(-4.0, at_20 - (f - 20));
    return v;
  };
  GaitEventOptions o = opts(fps);
  o.landed_speed = 2.4;  // 0.6 x the belt
  o.landed_lead_s = 0.06;
  auto strike_of = [&](const std::vector<double>& v) {
    const auto c = find_contacts(clearance, o, v);
    EXPECT_EQ(c.size(), 1U);
    return c.empty() ? -1.0 : c.front().start_frame;
  };
  // Moving forwards at 6 a frame at the crossing (20.5 -> 5.5): skimming.
  // Its speed is -2.4 at frame 28.4.
  EXPECT_NEAR(strike_of(speed_from(6.0)), 28.4, 1e-9);
  // Slowly forwards at the crossing (1.5 - 0.5 = 1.0): -2.4 at frame 23.9.
  EXPECT_NEAR(strike_of(speed_from(1.5)), 23.9, 1e-9);
  // Already carried back with the belt (-4) at the crossing (a foot whose level sits
  // low reaches it late): the strike where it reached -2.4, 2.1 frames before.
  EXPECT_NEAR(strike_of(speed_from(-4.0)), 18.4, 1e-9);
  // ... but no further back than landed_lead_s (7.2 frames here).
  EXPECT_NEAR(strike_of(speed_from(-12.0)), 20.5, 1e-9);
  // Without a speed series, or with landed_speed 0, the crossing decides.
  EXPECT_NEAR(find_contacts(clearance, o).front().start_frame, 20.5, 1e-9);
  o.landed_speed = 0;
  EXPECT_NEAR(strike_of(speed_from(6.0)), 20.5, 1e-9);
  // A foot that never takes on the belt's motion within the contact keeps its crossing.
  o.landed_speed = 2.4;
  std::vector<double> forwards(100, 6.0);
  EXPECT_NEAR(strike_of(forwards), 20.5, 1e-9);
  // detect_gait_events passes each side its own series.
  const std::vector<double> far(100, 50.0);
  auto events = detect_gait_events(clearance, far, o, speed_from(6.0), {});
  ASSERT_TRUE(events.is_ok());
  ASSERT_FALSE(events->empty());
  EXPECT_EQ(events->front().type, GaitEventType::kFootStrike);
  EXPECT_NEAR(events->front().frame, 28.4, 1e-9);
}

TEST(BeltLine, RollingLevelFollowsADriftingBelt) {
  // Both feet; the belt's apparent row drifts by 6 px over 10 s (light).
  const double fps = 120;
  std::vector<double> y[2];
  for (int side = 0; side < 2; ++side) {
    const auto c = foot(fps, 10, side * 0.35, 0.7, 0.23, 800);
    for (std::size_t f = 0; f < c.size(); ++f) {
      const double belt = 300.0 + 6.0 * static_cast<double>(f) / static_cast<double>(c.size());
      y[side].push_back(belt - std::min(c[f], 120.0));
    }
  }
  y[0][500] = NAN;
  const auto level = rolling_belt_line(y[0], 120, -1.0);
  ASSERT_EQ(level.size(), y[0].size());
  for (const std::size_t f : {150U, 600U, 1050U}) {
    const double belt = 300.0 + 6.0 * static_cast<double>(f) / static_cast<double>(level.size());
    EXPECT_NEAR(level[f], belt, 0.5) << f;
  }
  const auto global = find_belt_line(y[0]);
  ASSERT_TRUE(global.has_value());
  EXPECT_GT(std::abs(global->y_px - 300.3), 2.0);  // one level for the clip misses by ~3 px
  // Too few samples in the window: the fallback.
  const std::vector<double> sparse(50, NAN);
  const auto none = rolling_belt_line(sparse, 10, 42.0);
  for (double v : none)
    EXPECT_EQ(v, 42.0);
}

TEST(BeltLine, FoundFromNoisyFeetWithinANoiseSigma) {
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0, 1.5);
  std::vector<double> y;
  for (int side = 0; side < 2; ++side) {
    const auto c = foot(120, 8, side * 0.35, 0.7, 0.23, 800);
    for (double v : c)
      y.push_back(300.0 - std::min(v, 120.0) + noise(rng));  // belt at row 300, 1.5 px noise
  }
  y[7] = NAN;
  const auto belt = find_belt_line(y);
  ASSERT_TRUE(belt.has_value());
  EXPECT_NEAR(belt->y_px, 300, 1.5);
  EXPECT_GT(belt->spread_px, 1.0);
  EXPECT_LT(belt->spread_px, 6.0);
  EXPECT_FALSE(find_belt_line(std::vector<double>(10, 3.0)).has_value());
}

// Constructed feet carried back along a belt that slopes by 0.07 (4 degrees)
// in the image, with 1 px of noise: the slope comes back, and a foot that
// never moves, or too few samples, give none.
TEST(BeltSlope, FoundFromFeetCarriedAlongARolledBelt) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 1.0);
  const double fps = 120, slope = 0.07;
  std::vector<double> x[2], y[2];
  for (int side = 0; side < 2; ++side) {
    const auto c = foot(fps, 8, side * 0.35, 0.7, 0.23, 800);
    const double stride_s = 0.7, contact_s = 0.23;
    for (std::size_t f = 0; f < c.size(); ++f) {
      // On the belt the foot moves back 80 px over the contact, in swing forward again.
      const double t =
          std::fmod(static_cast<double>(f) / fps - side * 0.35 + 10 * stride_s, stride_s);
      const double u = t < contact_s ? t / contact_s : 1 - (t - contact_s) / (stride_s - contact_s);
      x[side].push_back(200 - 80 * u + noise(rng));
      y[side].push_back(300 + slope * (x[side].back() - 160) - std::min(c[f], 60.0) + noise(rng));
    }
  }
  const SolePointTrack tracks[2] = {{x[0], y[0]}, {x[1], y[1]}};
  const auto found = find_belt_slope(tracks, 1.0);
  ASSERT_TRUE(found.has_value());
  EXPECT_NEAR(found->dy_per_dx, slope, 0.005);
  EXPECT_GT(found->density, found->level_density);
  const std::vector<double> still(200, 5.0), few(10, 1.0);
  const SolePointTrack none[2] = {{still, y[0]}, {few, few}};
  EXPECT_FALSE(find_belt_slope(none, 1.0).has_value());
  EXPECT_FALSE(find_belt_slope(tracks, 0.0).has_value());
}

TEST(BeltSpeed, StanceSlopeAndScale) {
  const double fps = 120;
  std::vector<double> x(240, NAN);
  for (int f = 20; f < 60; ++f)
    x[static_cast<std::size_t>(f)] = 400 - 700.0 * f / fps;  // 700 px/s backwards
  for (int f = 100; f < 140; ++f)
    x[static_cast<std::size_t>(f)] = 410 - 710.0 * f / fps;
  const std::vector<ContactInterval> contacts = {{20, 59, true, true}, {100, 139, true, true}};
  const auto v = stance_foot_velocity_px_per_s(x, contacts, fps);
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(*v, -705, 1e-6);
  EXPECT_NEAR(px_per_m_from_leg_length(0.491 * 1.8 * 200, 1.8), 200, 1e-9);
  std::vector<double> hip_in_place = {300, 305, 298, 302}, hip_moving = {100, 200, 300, 400};
  EXPECT_TRUE(looks_like_treadmill(hip_in_place, 150));
  EXPECT_FALSE(looks_like_treadmill(hip_moving, 150));
}

}  // namespace
}  // namespace stridecam
