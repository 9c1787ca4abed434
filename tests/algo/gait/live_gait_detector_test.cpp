// The live gait detector against the offline one on constructed clearance
// curves (piecewise linear, so the live detector's zero-phase smoothing
// leaves every threshold crossing where it is): after the warm-up both must
// find the same events to the microsecond, and the same strides. Then on the
// real RBDS001 foot markers against the force plate.
#include "algo/gait/live_gait_detector.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/algo/gait/fukuchi_trial.hpp"
#include "tests/support/allocation_guard.hpp"

namespace stridecam {
namespace {

constexpr double kBeltY = 300;          // image row of the belt
constexpr double kFootLength = 200;     // px: threshold 0.05 x 200 = 10 px
constexpr double kThreshold = 10;       // what the offline detector is given
constexpr double kWarmUpMarginS = 1.6;  // compare after the warm-up and the first stride

// A foot that is on the belt for `contact_s` every `stride_s` and moves
// linearly (`speed` px/s) off and back; the corners sit 40 ms from the
// threshold crossings, beyond the smoothing kernel.
std::vector<double> foot(double fps, double seconds, double phase_s, double stride_s,
                         double contact_s, double speed) {
  std::vector<double> c;
  for (int f = 0; f < static_cast<int>(seconds * fps); ++f) {
    const double t = std::fmod(f / fps - phase_s + 10 * stride_s, stride_s);
    c.push_back(t < contact_s ? 0.0 : speed * std::min(stride_s - t, t - contact_s));
  }
  return c;
}

struct LiveRun {
  std::vector<GaitEvent> events;
  std::vector<Stride> strides;
};

// Clearance series -> frames with heel and ball that far above the belt,
// plus `zigzag_px` of alternating noise (+, -, +, ...: all at the Nyquist
// frequency, which the binomial kernel removes exactly).
LiveRun run_live(LiveGaitDetector& live, const std::vector<double>& right,
                 const std::vector<double>& left, double fps, double zigzag_px = 0) {
  LiveRun out;
  auto collect = [&] {
    out.events.insert(out.events.end(), live.events().begin(), live.events().end());
    out.strides.insert(out.strides.end(), live.strides().begin(), live.strides().end());
  };
  for (std::size_t i = 0; i < right.size(); ++i) {
    LiveGaitSample s;
    s.time_s = static_cast<double>(i) / fps;
    s.frame = static_cast<double>(i);
    s.valid = std::isfinite(right[i]) && std::isfinite(left[i]);
    const double c[2] = {right[i], left[i]};
    const double noise = i % 2 == 0 ? zigzag_px : -zigzag_px;
    for (int side = 0; side < 2; ++side)
      s.feet[side] = {kBeltY - c[side] + noise, kBeltY - c[side] + noise, kFootLength};
    live.push(s);
    collect();
  }
  live.finish();
  collect();
  std::sort(out.events.begin(), out.events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  return out;
}

LiveRun run_live(const std::vector<double>& right, const std::vector<double>& left, double fps) {
  LiveGaitDetector live;
  LiveGaitOptions o;
  o.fps = fps;
  EXPECT_TRUE(live.configure(o).is_ok());
  return run_live(live, right, left, fps);
}

std::vector<GaitEvent> from_time(const std::vector<GaitEvent>& events, double from_s) {
  std::vector<GaitEvent> out;
  for (const GaitEvent& e : events)
    if (e.time_s >= from_s) out.push_back(e);
  return out;
}

void expect_same_events(const std::vector<GaitEvent>& found,
                        const std::vector<GaitEvent>& expected) {
  ASSERT_EQ(found.size(), expected.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_EQ(found[i].side, expected[i].side) << i;
    EXPECT_EQ(found[i].type, expected[i].type) << i;
    EXPECT_NEAR(found[i].time_s, expected[i].time_s, 1e-9) << i;
    EXPECT_NEAR(found[i].frame, expected[i].frame, 1e-6) << i;
  }
}

// Live == offline for everything after `from_s`.
void expect_same_as_offline(const std::vector<double>& right, const std::vector<double>& left,
                            double fps, double from_s, int min_events, int min_strides) {
  GaitEventOptions o;
  o.fps = fps;
  o.contact_threshold = kThreshold;
  o.toe_off_threshold = kToeOffClearancePerFootLength * kFootLength;
  auto offline = detect_gait_events(right, left, o);
  ASSERT_TRUE(offline.is_ok());
  const std::vector<GaitEvent> expected = from_time(offline.value(), from_s);
  const LiveRun live = run_live(right, left, fps);
  const std::vector<GaitEvent> found = from_time(live.events, from_s);
  expect_same_events(found, expected);
  EXPECT_GE(static_cast<int>(found.size()), min_events);
  std::vector<Stride> expected_strides;
  for (const Stride& s : strides_from_events(offline.value(), std::nullopt))
    if (s.strike_s >= from_s) expected_strides.push_back(s);
  std::vector<Stride> strides;
  for (const Stride& s : live.strides)
    if (s.strike_s >= from_s) strides.push_back(s);
  ASSERT_EQ(strides.size(), expected_strides.size());
  EXPECT_GE(static_cast<int>(strides.size()), min_strides);
  for (std::size_t i = 0; i < strides.size(); ++i) {
    EXPECT_EQ(strides[i].side, expected_strides[i].side);
    EXPECT_NEAR(strides[i].strike_s, expected_strides[i].strike_s, 1e-9);
    EXPECT_NEAR(strides[i].stride_time_s, expected_strides[i].stride_time_s, 1e-9);
    EXPECT_NEAR(strides[i].contact_time_s, expected_strides[i].contact_time_s, 1e-9);
    EXPECT_NEAR(strides[i].flight_time_s, expected_strides[i].flight_time_s, 1e-9);
  }
}

TEST(LiveGaitDetector, RunningGivesTheExactEventsAndStrides) {
  const double fps = 120, stride = 0.7, contact = 0.23, v = 250;  // 10 px = 40 ms from contact
  const double phase = 0.3037;
  const auto right = foot(fps, 8, phase, stride, contact, v);
  const auto left = foot(fps, 8, phase + stride / 2, stride, contact, v);
  const LiveRun live = run_live(right, left, fps);
  const double lift_s = kToeOffClearancePerFootLength * kFootLength / v;  // 16 px: 64 ms
  int strikes = 0, offs = 0;
  for (const GaitEvent& e : live.events) {
    const double p = e.side == kRight ? phase : phase + stride / 2;
    const double t = std::fmod(e.time_s - p + 10 * stride, stride);
    if (e.type == GaitEventType::kFootStrike) {
      EXPECT_NEAR(stride - t, 0.04, 1e-9) << e.time_s;  // crosses 10 px 40 ms before contact
      ++strikes;
    } else {
      EXPECT_NEAR(t - contact, lift_s, 1e-9) << e.time_s;  // rises through the toe-off threshold
      ++offs;
    }
    EXPECT_NEAR(e.frame, e.time_s * fps, 1e-9);
  }
  // 8 s, 1 s of warm-up: 10 strikes and toe-offs of each foot at least.
  EXPECT_GE(strikes, 19);
  EXPECT_GE(offs, 19);
  ASSERT_GE(live.strides.size(), 16u);
  for (const Stride& s : live.strides) {
    EXPECT_NEAR(s.stride_time_s, stride, 1e-9);
    EXPECT_NEAR(s.contact_time_s, contact + 0.04 + lift_s, 1e-9);
    EXPECT_NEAR(s.flight_time_s, stride / 2 - contact - 0.04 - lift_s, 1e-9);
    EXPECT_NEAR(s.step_time_s, stride / 2, 1e-9);
    EXPECT_TRUE(std::isnan(s.stride_length_m));
  }
  expect_same_as_offline(right, left, fps, kWarmUpMarginS, 38, 16);
}

TEST(LiveGaitDetector, NothingBeforeTheWarmUpAndLatencyIsBounded) {
  const double fps = 120, stride = 0.7, contact = 0.23, v = 250;
  const auto right = foot(fps, 6, 0.1, stride, contact, v);
  const auto left = foot(fps, 6, 0.1 + stride / 2, stride, contact, v);
  LiveGaitDetector live;
  LiveGaitOptions o;
  o.fps = fps;
  ASSERT_TRUE(live.configure(o).is_ok());
  EXPECT_EQ(live.smoothing_delay_frames(), 2);
  double max_latency_s = 0;
  for (std::size_t i = 0; i < right.size(); ++i) {
    LiveGaitSample s;
    s.time_s = static_cast<double>(i) / fps;
    s.frame = static_cast<double>(i);
    s.valid = true;
    s.feet[kRight] = {kBeltY - right[i], kBeltY - right[i], kFootLength};
    s.feet[kLeft] = {kBeltY - left[i], kBeltY - left[i], kFootLength};
    live.push(s);
    for (const GaitEvent& e : live.events()) {
      EXPECT_GE(s.time_s, o.warm_up_s);
      max_latency_s = std::max(max_latency_s, s.time_s - e.time_s);
    }
  }
  EXPECT_TRUE(live.levels_ready());
  for (int side = 0; side < 2; ++side)
    EXPECT_DOUBLE_EQ(live.heel_level_px(side), kBeltY) << side;
  EXPECT_DOUBLE_EQ(live.contact_threshold_px(), kThreshold);
  // The swing rule's 0.12 s plus the smoothing's two frames, within a frame,
  // from the leave crossing; the toe-off is timed up to (16 - 10) px / v later.
  EXPECT_LE(max_latency_s, o.min_swing_s + 3.0 / fps);
  EXPECT_GE(max_latency_s,
            o.min_swing_s - (kToeOffClearancePerFootLength * kFootLength - kThreshold) / v);
}

// Forward speed (px per frame, the displacement from the frame before) of a
// foot on foot()'s clearance: -3 on the belt, +4 in swing, and across its
// strike crossing (40 ms before contact) a ramp from +4 ten frames before it
// to -3 twenty frames after: still swinging forwards at the crossing (+1.67,
// above 0.3 x 3), it moves back at 0.6 x 3 14.86 frames after.
std::vector<double> skimming_speed(double fps, double seconds, double phase_s, double stride_s,
                                   double contact_s) {
  std::vector<double> v;
  for (int f = 0; f < static_cast<int>(seconds * fps); ++f) {
    const double t = std::fmod(f / fps - phase_s + 10 * stride_s, stride_s);
    const double g =
        (t < contact_s ? t + 0.04 : t - stride_s + 0.04) * fps;  // frames from the crossing
    v.push_back(g >= -10 && g <= 20 ? 4.0 - (g + 10) * 7.0 / 30.0 : t < contact_s ? -3.0 : 4.0);
  }
  return v;
}

// The live events of feet at clearances right/left whose heel-toe midpoints
// move by speed[side][frame] + shift a frame (toes ahead: facing right).
std::vector<GaitEvent> run_live_moving(LiveGaitDetector& live, const std::vector<double>& right,
                                       const std::vector<double>& left,
                                       const std::vector<double> speed[2], double shift,
                                       double fps) {
  std::vector<GaitEvent> found;
  double x[2] = {0, 0};
  for (std::size_t i = 0; i < right.size(); ++i) {
    LiveGaitSample s;
    s.time_s = static_cast<double>(i) / fps;
    s.frame = static_cast<double>(i);
    s.valid = true;
    const double c[2] = {right[i], left[i]};
    for (int side = 0; side < 2; ++side) {
      x[side] += speed[side][i] + shift;
      s.feet[side] = {kBeltY - c[side], kBeltY - c[side], kFootLength, x[side], 100.0};
    }
    live.push(s);
    found.insert(found.end(), live.events().begin(), live.events().end());
  }
  live.finish();
  found.insert(found.end(), live.events().begin(), live.events().end());
  std::sort(found.begin(), found.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  return found;
}

// Feet on a belt that carries them back at 3 a frame, with long stances (most
// samples on the belt move at exactly that, so it is their median), compared
// from 4 s, once the statistics have settled.
struct BeltFeet {
  static constexpr double fps = 120, stride = 1.0, contact = 0.55, phase = 0.3037, seconds = 12;
  static constexpr double from_s = 4.0;
  std::vector<double> right = foot(fps, seconds, phase, stride, contact, 250);
  std::vector<double> left = foot(fps, seconds, phase + stride / 2, stride, contact, 250);

  // skimming_speed's profile, the belt's motion taken on `early_s` sooner.
  std::array<std::vector<double>, 2> speeds(double early_s) const {
    return {skimming_speed(fps, seconds, phase - early_s, stride, contact),
            skimming_speed(fps, seconds, phase + stride / 2 - early_s, stride, contact)};
  }
  // Checks that every strike from from_s lies `expected_s` from its contact's
  // start (the clearance crossing is 40 ms before it); their number.
  int strikes_at(const std::vector<GaitEvent>& found, double expected_s) const {
    int n = 0;
    for (const GaitEvent& e : from_time(found, from_s)) {
      if (e.type != GaitEventType::kFootStrike) continue;
      const double start = e.side == kRight ? phase : phase + stride / 2;
      EXPECT_NEAR(std::remainder(e.time_s - start, stride), expected_s, 1e-9) << e.time_s;
      ++n;
    }
    return n;
  }
  // The live detector's events on these feet, configured by `lo`, every
  // speed `shift` higher.
  std::vector<GaitEvent> live_events(LiveGaitDetector& live, const LiveGaitOptions& lo,
                                     const std::array<std::vector<double>, 2>& speed,
                                     double shift = 0) const {
    EXPECT_TRUE(live.configure(lo).is_ok());
    return run_live_moving(live, right, left, speed.data(), shift, fps);
  }
  // The offline detector on the same clearances and speeds.
  std::vector<GaitEvent> offline(const std::array<std::vector<double>, 2>& speed) const {
    GaitEventOptions o;
    o.fps = fps;
    o.contact_threshold = kThreshold;
    o.toe_off_threshold = kToeOffClearancePerFootLength * kFootLength;
    o.landed_speed = kLandedSpeedPerBeltSpeed * 3.0;
    o.landed_lead_s = kLandedLeadS;
    auto events = detect_gait_events(right, left, o, speed[0], speed[1]);
    EXPECT_TRUE(events.is_ok());
    return events.is_ok() ? events.value() : std::vector<GaitEvent>{};
  }
};

TEST(LiveGaitDetector, ASkimmingFootStrikesWhereItMovesWithTheBeltAsOffline) {
  const BeltFeet feet;
  const auto speed = feet.speeds(0.0);
  LiveGaitDetector live;
  LiveGaitOptions lo;
  lo.fps = feet.fps;
  const std::vector<GaitEvent> found = feet.live_events(live, lo, speed);
  EXPECT_DOUBLE_EQ(live.belt_px_per_frame(), 3.0);
  // The strike is 14.86 frames after the crossing.
  EXPECT_GE(feet.strikes_at(found, -0.04 + (-10 + 5.8 * 30 / 7) / feet.fps), 14);
  // The offline detector given the same speeds finds the same events.
  expect_same_events(from_time(found, feet.from_s), from_time(feet.offline(speed), feet.from_s));
  // Without the rule the strikes are the crossings, 40 ms before contact.
  lo.skimming_speed_per_belt_speed = 0;
  ASSERT_TRUE(live.configure(lo).is_ok());
  EXPECT_GE(feet.strikes_at(run_live(live, feet.right, feet.left, feet.fps).events, -0.04), 14);
  // On the ground (every speed 2.9 higher: the stance foot all but stands
  // still, 0.1 a frame or 12 px/s against a 200 px foot) there is no belt to
  // move with, and the crossings time the strikes again.
  lo.skimming_speed_per_belt_speed = kSkimmingSpeedPerBeltSpeed;
  const std::vector<GaitEvent> ground = feet.live_events(live, lo, speed, 2.9);
  EXPECT_EQ(live.belt_px_per_frame(), 0.0);
  EXPECT_GE(feet.strikes_at(ground, -0.04), 14);
}

// A foot that sinks in stance reaches its level late: here it has taken on
// the belt's motion 20 frames earlier than the skimming feet above, so at the
// crossing it already moves back at the belt's speed. Its strike is where its
// backward speed reached the landed speed, 5.14 frames before the crossing,
// live as offline; without the lead, the crossing.
TEST(LiveGaitDetector, AFootAlreadyMovingWithTheBeltStrikesWhereItTookItsSpeedAsOffline) {
  const BeltFeet feet;
  const auto speed = feet.speeds(20 / feet.fps);
  LiveGaitDetector live;
  LiveGaitOptions lo;
  lo.fps = feet.fps;
  const std::vector<GaitEvent> found = feet.live_events(live, lo, speed);
  ASSERT_DOUBLE_EQ(live.belt_px_per_frame(), 3.0);
  EXPECT_GE(feet.strikes_at(found, -0.04 + (-10 + 5.8 * 30 / 7 - 20) / feet.fps), 14);
  expect_same_events(from_time(found, feet.from_s), from_time(feet.offline(speed), feet.from_s));
  lo.landed_lead_s = 0;
  EXPECT_GE(feet.strikes_at(feet.live_events(live, lo, speed), -0.04), 14);
}

// At 60 fps (3-tap kernel): a swinging foot's 72 ms dip to 1 px is no
// contact, a stance lift of 80 ms above the threshold is merged, and an
// untracked gap around a strike cuts the contact without inventing events.
TEST(LiveGaitDetector, DipsLiftsAndGapsFollowTheOfflineRules) {
  const double fps = 60, stride = 0.7, contact = 0.25, v = 250;
  auto right = foot(fps, 9, 0.2, stride, contact, v);  // stance 2.3-2.55 s, swing to 3.0 s
  auto left = foot(fps, 9, 0.2 + stride / 2, stride, contact, v);  // stance 2.65-2.9 s
  auto at = [&](double t) { return static_cast<std::size_t>(std::lround(t * fps)); };
  for (std::size_t i = at(2.675); i <= at(2.875); ++i) {
    const double dt = std::abs(static_cast<double>(i) / fps - 2.775);
    right[i] = std::min(right[i], 1.0 + v * dt);
  }
  for (std::size_t i = at(2.69); i <= at(2.87); ++i) {
    const double dt = std::abs(static_cast<double>(i) / fps - 2.78);
    left[i] = std::max(left[i], std::max(0.0, 20.0 - v * dt));
  }
  // Both untracked for 0.15 s around the right strike of 4.4 s.
  for (std::size_t i = at(4.35); i < at(4.5); ++i)
    right[i] = left[i] = NAN;
  expect_same_as_offline(right, left, fps, kWarmUpMarginS, 30, 10);

  const LiveRun live = run_live(right, left, fps);
  for (const GaitEvent& e : live.events) {
    if (e.side == kRight) {
      EXPECT_FALSE(e.time_s > 2.7 && e.time_s < 2.85) << "dip: " << e.time_s;
      EXPECT_FALSE(e.time_s > 4.3 && e.time_s < 4.55) << "gap: " << e.time_s;
    } else {
      EXPECT_FALSE(e.time_s > 2.7 && e.time_s < 2.86) << "lift: " << e.time_s;
    }
  }
}

// Tracked feet are noisy: a stance foot that rises between the contact and
// the leave threshold (here for 0.16 s, longer than the swing rule merges)
// stays on the belt, as offline with the same two thresholds; with the
// contact threshold alone the stance would split in two.
// The toe-off is timed where the foot rises through the toe-off threshold,
// above the leave threshold (the default, 16 px) or below it (12 px).
TEST(LiveGaitDetector, AStanceStaysOnTheBeltBelowTheLeaveThreshold) {
  const double fps = 120, stride = 0.7, contact = 0.36, v = 250;
  auto right = foot(fps, 8, 0.2, stride, contact, v);
  const auto left = foot(fps, 8, 0.2 + stride / 2, stride, contact, v);
  const double zigzag = 1.0;  // sigma 2.42 px: leave = 10 + 3 x 0.44 x 2.42 = 13.2 px
  // In every right stance (from 0.2 + k x 0.7 s): up to 11.6 px from 0.10 to 0.28 s.
  const double bump = 11.6;
  for (std::size_t i = 0; i < right.size(); ++i) {
    const double t = std::fmod(static_cast<double>(i) / fps - 0.2 + 10 * stride, stride);
    const double up = std::min({1.0, (t - 0.10) / 0.03, (0.31 - t) / 0.03});
    if (up > 0) right[i] = std::max(right[i], bump * up);
  }
  for (const double toe_off_per_foot : {kToeOffClearancePerFootLength, 0.06}) {
    LiveGaitDetector live;
    LiveGaitOptions o;
    o.fps = fps;
    o.toe_off_clearance_per_foot_length = toe_off_per_foot;
    ASSERT_TRUE(live.configure(o).is_ok());
    const LiveRun run = run_live(live, right, left, fps, zigzag);
    EXPECT_DOUBLE_EQ(live.contact_threshold_px(), kThreshold);
    ASSERT_GT(live.leave_threshold_px(), bump);
    ASSERT_LT(live.leave_threshold_px(), bump + 3);
    EXPECT_DOUBLE_EQ(live.toe_off_threshold_px(), toe_off_per_foot * kFootLength);

    GaitEventOptions offline;
    offline.fps = fps;
    offline.contact_threshold = kThreshold;
    offline.leave_threshold = live.leave_threshold_px();
    offline.toe_off_threshold = live.toe_off_threshold_px();
    auto with_leave = detect_gait_events(right, left, offline);
    ASSERT_TRUE(with_leave.is_ok());
    // Up to the clip's last stride: its end cuts the live detector's
    // smoothing window before the last lift reaches the toe-off threshold.
    const auto until = [](std::vector<GaitEvent> events) {
      std::erase_if(events, [](const GaitEvent& e) { return e.time_s > 7.9; });
      return events;
    };
    const std::vector<GaitEvent> found = until(from_time(run.events, kWarmUpMarginS));
    expect_same_events(found, until(from_time(with_leave.value(), kWarmUpMarginS)));
    EXPECT_GE(found.size(), 30u);
    for (const GaitEvent& e : found) {
      const double t = std::fmod(e.time_s - (e.side == kRight ? 0.2 : 0.55) + 10 * stride, stride);
      // The foot leaves at the toe-off threshold, rising at v.
      if (e.type == GaitEventType::kToeOff) {
        EXPECT_NEAR(t, contact + live.toe_off_threshold_px() / v, 1e-9) << e.time_s;
      }
    }
    offline.leave_threshold = 0;
    auto without = detect_gait_events(right, left, offline);
    ASSERT_TRUE(without.is_ok());
    EXPECT_GE(from_time(without.value(), kWarmUpMarginS).size(), found.size() + 8);
  }
}

// The stance levels are those of the last level_window_s only: after the
// camera is knocked 10 px up, the levels follow within the window.
TEST(LiveGaitDetector, TheLevelsForgetWhatIsOlderThanTheirWindow) {
  const double fps = 120;
  LiveGaitOptions o;
  o.fps = fps;
  o.level_window_s = 2.0;
  LiveGaitDetector live;
  ASSERT_TRUE(live.configure(o).is_ok());
  const auto right = foot(fps, 9, 0.2, 0.7, 0.23, 250);
  const auto left = foot(fps, 9, 0.55, 0.7, 0.23, 250);
  for (std::size_t i = 0; i < right.size(); ++i) {
    const double t = static_cast<double>(i) / fps;
    const double belt = t < 5.0 ? kBeltY : kBeltY - 10;
    LiveGaitSample s;
    s.time_s = t;
    s.frame = static_cast<double>(i);
    s.valid = true;
    s.feet[kRight] = {belt - right[i], belt - right[i], kFootLength};
    s.feet[kLeft] = {belt - left[i], belt - left[i], kFootLength};
    live.push(s);
    if (std::abs(t - 4.9) < 0.5 / fps) {
      EXPECT_DOUBLE_EQ(live.heel_level_px(kRight), kBeltY);
      EXPECT_DOUBLE_EQ(live.heel_level_px(kLeft), kBeltY);
    }
    // A window and a statistics period after the step only the new level is
    // left (a window of 4 s would still hold 1.8 s of the old one).
    if (std::abs(t - 7.5) < 0.5 / fps) {
      for (int side = 0; side < 2; ++side) {
        EXPECT_DOUBLE_EQ(live.heel_level_px(side), kBeltY - 10) << side;
        EXPECT_DOUBLE_EQ(live.ball_level_px(side), kBeltY - 10) << side;
      }
    }
  }
}

// The tracker misses one stance of the right foot before the median rule has
// strides to work with: the 1.4 s "stride" over it holds two left strikes
// and is not reported.
TEST(LiveGaitDetector, AMissedStrikeGivesNoDoubleStride) {
  const double fps = 120, stride = 0.7, contact = 0.23, v = 250;
  auto right = foot(fps, 6, 0.2, stride, contact, v);  // stances from 1.6, 2.3, 3.0 s
  const auto left = foot(fps, 6, 0.2 + stride / 2, stride, contact, v);
  for (std::size_t i = 0; i < right.size(); ++i) {
    const double t = static_cast<double>(i) / fps;
    if (t > 2.25 && t < 2.6) right[i] = 30;  // the 2.3 s stance is never seen
  }
  const LiveRun live = run_live(right, left, fps);
  int right_strides = 0;
  for (const Stride& s : live.strides) {
    EXPECT_NEAR(s.stride_time_s, stride, 1e-9) << s.strike_s;
    right_strides += s.side == kRight ? 1 : 0;
  }
  EXPECT_GE(live.strides.size(), 8u);
  EXPECT_GE(right_strides, 3);
}

TEST(LiveGaitDetector, PushNeverAllocates) {
  const double fps = 120;
  const auto right = foot(fps, 12, 0.3, 0.7, 0.23, 250);
  const auto left = foot(fps, 12, 0.65, 0.7, 0.23, 250);
  LiveGaitDetector live;
  LiveGaitOptions o;
  o.fps = fps;
  ASSERT_TRUE(live.configure(o).is_ok());
  std::size_t strides = 0;
  stridecam::testing::AllocationGuard guard;
  for (std::size_t i = 0; i < right.size(); ++i) {
    LiveGaitSample s;
    s.time_s = static_cast<double>(i) / fps;
    s.frame = static_cast<double>(i);
    s.valid = i % 97 != 0;
    // Feet swinging to and fro (the belt's slope is searched for too).
    const double x = 200 + 40 * std::sin(2 * M_PI * s.time_s / 0.7);
    s.feet[kRight] = {kBeltY - right[i], kBeltY - right[i], kFootLength, x, 1, x, x + 20};
    s.feet[kLeft] = {kBeltY - left[i], kBeltY - left[i], kFootLength, x, 1, x, x + 20};
    live.push(s);
    strides += live.strides().size();
  }
  EXPECT_EQ(guard.allocations(), 0u);
  EXPECT_GT(strides, 10u);
  EXPECT_LT(std::abs(live.belt_slope()), 0.01);  // searched, and level
}

// RBDS001: heel (Heel.Bottom) and ball (the lower of the MT1/MT5 markers,
// the metatarsal point nearest the sole) heights as image rows, 150 Hz, frame
// by frame into the live detector; events vs the force plate. (The lower
// marker: the others sit higher above the sole.)
struct MarkerRun {
  std::vector<GaitEvent> found;
  std::vector<Stride> strides;
  double max_latency_s = 0;
  double elapsed_s = 0;
  double threshold_px = 0;
};

// The markers frame by frame into `live`; the left foot `left_raise_mm`
// higher in the image (a far foot, seen by a camera above the belt); with
// `roll_deg`, the image rolled by that much (the sole points' columns given).
MarkerRun run_markers(const testing::MarkerTable& markers, LiveGaitDetector& live,
                      double left_raise_mm, double roll_deg = 0) {
  const double c = std::cos(roll_deg * M_PI / 180), sn = std::sin(roll_deg * M_PI / 180);
  auto rolled = [&](double& x, double& y) {
    const double rx = c * x - sn * y, ry = sn * x + c * y;
    x = rx;
    y = ry;
  };
  MarkerRun run;
  const std::size_t n = markers.frames();
  const double fps = markers.rate_hz;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    LiveGaitSample s;
    s.time_s = static_cast<double>(i) / fps;
    s.frame = static_cast<double>(i);
    s.valid = true;
    for (int side = 0; side < 2; ++side) {
      const std::string p = side == kRight ? "R." : "L.";
      auto at = [&](const char* m, const char* axis) { return markers.column(p + m + axis)[i]; };
      const double raise = side == kLeft ? left_raise_mm : 0.0;
      // Image rows grow downwards: y = -height (mm as pixels).
      double heel_x = at("Heel.Bottom", "_X"), heel_y = -at("Heel.Bottom", "_Y") - raise;
      double ball_x = 0.5 * (at("MT1", "_X") + at("MT5", "_X"));
      double ball_y = std::max(-at("MT1", "_Y"), -at("MT5", "_Y")) - raise;
      const double length = std::hypot(ball_x - heel_x, ball_y - heel_y) / kBallOfFootFraction;
      s.feet[side] = {heel_y, ball_y, length};
      if (roll_deg != 0) {
        rolled(heel_x, heel_y);
        rolled(ball_x, ball_y);
        s.feet[side] = {heel_y, ball_y, length, 0.5 * (heel_x + ball_x), 1.0, heel_x, ball_x};
      }
      s.valid = s.valid && std::isfinite(heel_y) && std::isfinite(ball_y);
    }
    live.push(s);
    for (const GaitEvent& e : live.events()) {
      run.found.push_back(e);
      run.max_latency_s = std::max(run.max_latency_s, s.time_s - e.time_s);
    }
    run.strides.insert(run.strides.end(), live.strides().begin(), live.strides().end());
  }
  run.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.threshold_px = live.contact_threshold_px();
  std::sort(run.found.begin(), run.found.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  return run;
}

// RBDS001's markers and force-plate events, and a live detector for them.
class Rbds001Live : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
    markers = testing::load_markers(testing::fukuchi_dir() + "/RBDS001runT35_markers.csv");
    truth = testing::load_force_plate_events(testing::fukuchi_dir() + "/RBDS001runT35_events.csv");
    o.fps = markers.rate_hz;
    o.belt_speed_mps = 3.5;
    ASSERT_TRUE(live.configure(o).is_ok());
  }
  testing::MarkerTable markers;
  std::vector<GaitEvent> truth;
  LiveGaitOptions o;
  LiveGaitDetector live;
};

TEST_F(Rbds001Live, RealFootMarkersAgainstTheForcePlate) {
  const MarkerRun run = run_markers(markers, live, 0.0);
  const std::vector<GaitEvent>& found = run.found;
  const std::vector<Stride>& strides = run.strides;
  const double max_latency_s = run.max_latency_s;
  const double elapsed_s = run.elapsed_s;
  const std::size_t n = markers.frames();
  // The first 1.5 s are the warm-up (levels learnt from 1 s of frames).
  const auto m = testing::match_events(truth, found, 0.06, 1.5, 29.9);
  const auto fs = testing::match_events(
      [&] {
        std::vector<GaitEvent> v;
        for (const auto& e : truth)
          if (e.type == GaitEventType::kFootStrike) v.push_back(e);
        return v;
      }(),
      found, 0.06, 1.5, 29.9);
  const auto truth_params = summarize_strides(strides_from_events(truth, 3.5), std::nullopt);
  const auto live_params = summarize_strides(strides, std::nullopt);
  std::printf(
      "RBDS001 live: %zu events matched, MAE %.2f ms, bias %+.2f ms (strikes MAE %.2f ms), "
      "missed %d, false %d; threshold %.1f mm; max latency %.0f ms; %zu strides, %.4f Hz vs "
      "%.4f Hz, contact %.4f vs %.4f s, flight %.4f vs %.4f s; %.2f us/frame\n",
      m.errors_s.size(), 1e3 * m.mae_s(), 1e3 * m.mean_s(), 1e3 * fs.mae_s(), m.missed,
      m.false_events, live.contact_threshold_px(), 1e3 * max_latency_s, strides.size(),
      live_params.stride_frequency_hz.mean, truth_params.stride_frequency_hz.mean,
      live_params.contact_time_s.mean, truth_params.contact_time_s.mean,
      live_params.flight_time_s.mean, truth_params.flight_time_s.mean,
      1e6 * elapsed_s / static_cast<double>(n));
  EXPECT_EQ(m.missed, 0);
  EXPECT_EQ(m.false_events, 0);
  EXPECT_GE(m.errors_s.size(), 150u);
  // Offline (fukuchi_events_test, three markers, 10 mm): 3.5 ms. Live: 5.7 ms.
  EXPECT_LT(m.mae_s(), 0.008) << "MAE " << 1e3 * m.mae_s() << " ms";
  EXPECT_LE(max_latency_s, o.min_swing_s + 4.0 / o.fps);
  EXPECT_GE(static_cast<int>(strides.size()), truth_params.strides - 4);
  EXPECT_NEAR(live_params.stride_frequency_hz.mean / truth_params.stride_frequency_hz.mean, 1.0,
              0.003);
  EXPECT_NEAR(live_params.contact_time_s.mean / truth_params.contact_time_s.mean, 1.0, 0.05);
  EXPECT_NEAR(live_params.flight_time_s.mean / truth_params.flight_time_s.mean, 1.0, 0.1);
}

// Each foot its own stance level: a far foot 60 mm higher in the image (the
// contact threshold is 12.5 mm here) still lands, as offline.
TEST_F(Rbds001Live, AFarFootLandingHigherInTheImageStillMatchesTheForcePlate) {
  const MarkerRun run = run_markers(markers, live, 60.0);
  const auto m = testing::match_events(truth, run.found, 0.06, 1.5, 29.9);
  EXPECT_EQ(m.missed, 0);
  EXPECT_EQ(m.false_events, 0);
  EXPECT_LT(m.mae_s(), 0.008) << "MAE " << 1e3 * m.mae_s() << " ms";
  EXPECT_NEAR(live.heel_level_px(kRight) - live.heel_level_px(kLeft), 60.0, 5.0);
}

// A camera rolled by 5 degrees: the belt's slope is found from the feet (its
// first search ends 2 s after the warm-up) and the events after it match the
// force plate as the level camera's do. Measured from a level line, a stance
// foot rose or sank by 7 cm along the slanted belt.
TEST_F(Rbds001Live, ACameraRolledByFiveDegreesStillMatchesTheForcePlate) {
  for (const double roll_deg : {5.0, -5.0}) {
    SCOPED_TRACE(roll_deg);
    const MarkerRun run = run_markers(markers, live, 0.0, roll_deg);
    const auto m = testing::match_events(truth, run.found, 0.06, 3.5, 29.9);
    EXPECT_EQ(m.missed, 0);
    EXPECT_EQ(m.false_events, 0);
    EXPECT_LT(m.mae_s(), 0.008) << "MAE " << 1e3 * m.mae_s() << " ms";
    EXPECT_NEAR(std::atan(live.belt_slope()) * 180 / M_PI, roll_deg, 0.3);
    // The runner faces right (+x): the camera's roll is the belt's.
    EXPECT_NEAR(live.camera_roll_deg(), roll_deg, 0.3);
    ASSERT_TRUE(live.configure(o).is_ok());  // a new session for the next roll
  }
}

}  // namespace
}  // namespace stridecam
