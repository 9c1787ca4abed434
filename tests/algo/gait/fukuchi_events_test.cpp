// The event detector on real data: foot markers of the RBDS001 treadmill
// trial (150 Hz) against the force plate's strikes and toe-offs (300 Hz,
// 50 N threshold). Markers sit above the sole, so each marker's stance level
// is found the way the video path finds the belt line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "algo/gait/belt_line.hpp"
#include "algo/gait/belt_speed.hpp"
#include "algo/gait/gait_events.hpp"
#include "algo/gait/stride_parameters.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"

namespace stridecam {
namespace {

using testing::MarkerTable;

struct Trial {
  MarkerTable markers;
  std::vector<GaitEvent> truth;
  std::vector<double> clearance_mm[2];
  std::vector<double> foot_x_mm[2];
};

const Trial& trial() {
  static Trial* t = [] {
    auto* out = new Trial;
    out->markers = testing::load_markers(testing::fukuchi_dir() + "/RBDS001runT35_markers.csv");
    out->truth =
        testing::load_force_plate_events(testing::fukuchi_dir() + "/RBDS001runT35_events.csv");
    const std::size_t n = out->markers.frames();
    for (int side = 0; side < 2; ++side) {
      const std::string p = side == kRight ? "R." : "L.";
      out->clearance_mm[side].assign(n, INFINITY);
      for (const char* m : {"Heel.Bottom", "MT1", "MT5"}) {
        const auto& y = out->markers.column(p + m + "_Y");
        // find_belt_line expects image rows (down): negate the height.
        std::vector<double> down(n);
        for (std::size_t i = 0; i < n; ++i)
          down[i] = -y[i];
        const auto belt = find_belt_line(down);
        for (std::size_t i = 0; i < n; ++i)
          out->clearance_mm[side][i] = std::min(out->clearance_mm[side][i], y[i] + belt->y_px);
      }
      const auto& heel = out->markers.column(p + "Heel.Bottom_X");
      const auto& mt = out->markers.column(p + "MT1_X");
      out->foot_x_mm[side].resize(n);
      for (std::size_t i = 0; i < n; ++i)
        out->foot_x_mm[side][i] = 0.5 * (heel[i] + mt[i]);
    }
    return out;
  }();
  return *t;
}

GaitEventOptions options_for(double threshold_mm) {
  GaitEventOptions o;
  o.fps = trial().markers.rate_hz;
  o.contact_threshold = threshold_mm;
  return o;
}

TEST(FukuchiEvents, ThresholdSweepMatchesTheForcePlate) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  for (double thr : {5.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0}) {
    auto events =
        detect_gait_events(trial().clearance_mm[0], trial().clearance_mm[1], options_for(thr));
    ASSERT_TRUE(events.is_ok());
    std::vector<GaitEvent> fs, to, fs_t, to_t;
    for (const auto& e : events.value())
      (e.type == GaitEventType::kFootStrike ? fs : to).push_back(e);
    for (const auto& e : trial().truth)
      (e.type == GaitEventType::kFootStrike ? fs_t : to_t).push_back(e);
    const auto mfs = testing::match_events(fs_t, fs, 0.06, 0.05, 29.9);
    const auto mto = testing::match_events(to_t, to, 0.06, 0.05, 29.9);
    std::printf(
        "threshold %5.1f mm: strike bias %+6.1f ms mae %5.1f ms (miss %d false %d)  "
        "toe-off bias %+6.1f ms mae %5.1f ms (miss %d false %d)\n",
        thr, 1e3 * mfs.mean_s(), 1e3 * mfs.mae_s(), mfs.missed, mfs.false_events,
        1e3 * mto.mean_s(), 1e3 * mto.mae_s(), mto.missed, mto.false_events);
  }
}

// 10 mm above each marker's stance level: the sweep's best single threshold
// (strike and toe-off errors balance there).
constexpr double kThresholdMm = 10.0;

TEST(FukuchiEvents, StrikesAndToeOffsWithinFiveMilliseconds) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  auto events = detect_gait_events(trial().clearance_mm[0], trial().clearance_mm[1],
                                   options_for(kThresholdMm));
  ASSERT_TRUE(events.is_ok());
  const auto m = testing::match_events(trial().truth, events.value(), 0.06, 0.05, 29.9);
  EXPECT_EQ(m.missed, 0);
  EXPECT_EQ(m.false_events, 0);
  EXPECT_GE(m.errors_s.size(), 160U);  // 87 steps, two events each, in 30 s
  EXPECT_LT(m.mae_s(), 0.005) << "MAE " << 1e3 * m.mae_s() << " ms";
  std::printf("RBDS001 markers vs force plate: %zu events, MAE %.2f ms, bias %+.2f ms\n",
              m.errors_s.size(), 1e3 * m.mae_s(), 1e3 * m.mean_s());
}

TEST(FukuchiEvents, StrideParametersAgreeWithTheForcePlate) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  auto events = detect_gait_events(trial().clearance_mm[0], trial().clearance_mm[1],
                                   options_for(kThresholdMm));
  ASSERT_TRUE(events.is_ok());
  const auto found = summarize_strides(strides_from_events(events.value(), 3.5), std::nullopt);
  const auto truth = summarize_strides(strides_from_events(trial().truth, 3.5), std::nullopt);
  ASSERT_GE(truth.strides, 80);
  EXPECT_NEAR(found.strides, truth.strides, 2);
  EXPECT_NEAR(found.stride_frequency_hz.mean / truth.stride_frequency_hz.mean, 1.0, 0.003);
  EXPECT_NEAR(found.contact_time_s.mean / truth.contact_time_s.mean, 1.0, 0.03);
  EXPECT_NEAR(found.flight_time_s.mean / truth.flight_time_s.mean, 1.0, 0.05);
  EXPECT_NEAR(found.stride_length_m.mean / truth.stride_length_m.mean, 1.0, 0.003);
  // The data set's own summary: 0.233 s contact, 0.116 s flight, 2.86 steps/s.
  EXPECT_NEAR(truth.contact_time_s.mean, 0.233, 0.003);
  EXPECT_NEAR(truth.flight_time_s.mean, 0.116, 0.003);
  EXPECT_NEAR(2 * truth.stride_frequency_hz.mean, 2.86, 0.02);
  std::printf("contact %.4f vs %.4f s, flight %.4f vs %.4f s, stride %.4f vs %.4f Hz\n",
              found.contact_time_s.mean, truth.contact_time_s.mean, found.flight_time_s.mean,
              truth.flight_time_s.mean, found.stride_frequency_hz.mean,
              truth.stride_frequency_hz.mean);
}

TEST(FukuchiEvents, StanceFootMovesBackAtTheBeltSpeed) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  const GaitEventOptions o = options_for(kThresholdMm);
  double speeds[2];
  for (int side = 0; side < 2; ++side) {
    const auto contacts = find_contacts(trial().clearance_mm[side], o);
    const auto v = stance_foot_velocity_px_per_s(trial().foot_x_mm[side], contacts, o.fps);
    ASSERT_TRUE(v.has_value());
    speeds[side] = -*v / 1000.0;  // mm/s, X forward: the foot moves backwards
  }
  std::printf("stance foot speed: right %.3f m/s, left %.3f m/s (belt 3.5)\n", speeds[0],
              speeds[1]);
  EXPECT_NEAR(speeds[0], 3.5, 0.1);
  EXPECT_NEAR(speeds[1], 3.5, 0.1);
}

}  // namespace
}  // namespace stridecam
