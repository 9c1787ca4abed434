// Chooses the smoothing parameters by measurement: real joint-angle curves
// (RBDS001's mean hip, knee and ankle cycles at 3.5 m/s, Fukuchi et al.
// 2017), played at the trial's stride frequency, corrupted with tracker-like
// noise (tracking_noise.hpp: 2.5 deg jitter, 2 % gross errors of 10 deg, 1 %
// dropouts of 1-5 frames), smoothed, and compared with the clean curve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "algo/gait/fixed_lag_smoother.hpp"
#include "algo/gait/gait_defaults.hpp"
#include "algo/gait/series_smoother.hpp"
#include "algo/gait/smoothing_spline.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"
#include "tests/algo/gait/tracking_noise.hpp"

namespace stridecam {
namespace {

constexpr double kStrideHz = 1.4287;  // RBDS001 force plate, 3.5 m/s

// Periodic Catmull-Rom through the 101-point cycle (point 100 = point 0).
std::vector<double> play_cycle(const std::vector<double>& cycle, double fps, double seconds) {
  std::vector<double> out;
  const int m = 100;
  auto at = [&](int i) { return cycle[static_cast<std::size_t>(((i % m) + m) % m)]; };
  for (int f = 0; f < static_cast<int>(seconds * fps); ++f) {
    const double phase = std::fmod(f / fps * kStrideHz, 1.0) * m;
    const int i = static_cast<int>(phase);
    const double u = phase - i;
    const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    out.push_back(0.5 * (2 * p1 + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u +
                         (-p0 + 3 * p1 - 3 * p2 + p3) * u * u * u));
  }
  return out;
}

struct Rmse {
  double raw = 0, smoothed = 0;
};

struct Signals {
  std::vector<std::vector<double>> truth;
};

const Signals& signals(double fps) {
  static std::map<double, Signals> cache;
  auto& s = cache[fps];
  if (s.truth.empty())
    for (const char* c : {"RhipAngZ35", "RkneeAngZ35", "RankleAngZ35"})
      s.truth.push_back(play_cycle(testing::load_mean_cycle(c), fps, 12));
  return s;
}

// RMSE over all three joints and five noise seeds, frames away from the ends.
Rmse offline_rmse(double fps, double cutoff_hz) {
  double raw = 0, smooth = 0;
  int n_raw = 0, n_smooth = 0;
  for (const auto& truth : signals(fps).truth) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      std::vector<double> values, out;
      std::vector<std::uint8_t> valid, out_valid;
      testing::corrupt(truth, {.seed = seed}, values, valid);
      out.resize(values.size());
      out_valid.resize(values.size());
      EXPECT_TRUE(smooth_series(values, valid, {fps, cutoff_hz, 0.1}, out, out_valid).is_ok());
      for (std::size_t i = 60; i + 60 < truth.size(); ++i) {
        if (valid[i]) {
          raw += (values[i] - truth[i]) * (values[i] - truth[i]);
          ++n_raw;
        }
        if (out_valid[i]) {
          smooth += (out[i] - truth[i]) * (out[i] - truth[i]);
          ++n_smooth;
        }
      }
    }
  }
  return {std::sqrt(raw / n_raw), std::sqrt(smooth / n_smooth)};
}

double causal_rmse(double fps, double cutoff_hz, int lag) {
  double sum = 0;
  int n = 0;
  for (const auto& truth : signals(fps).truth) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      std::vector<double> values;
      std::vector<std::uint8_t> valid;
      testing::corrupt(truth, {.seed = seed}, values, valid);
      FixedLagSmoother live;
      EXPECT_TRUE(live.configure({fps, cutoff_hz, lag, static_cast<int>(0.1 * fps)}).is_ok());
      for (std::size_t k = 0; k < truth.size(); ++k) {
        const SmoothedSample s = live.push(valid[k], values[k]);
        if (!s.valid || k < static_cast<std::size_t>(lag) + 60) continue;
        const std::size_t i = k - static_cast<std::size_t>(lag);
        sum += (s.value - truth[i]) * (s.value - truth[i]);
        ++n;
      }
    }
  }
  return std::sqrt(sum / n);
}

TEST(SmoothingAccuracy, ChosenCutoffIsNearTheMeasuredBestAndBeatsRawTracking) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  for (double fps : {60.0, 120.0, 240.0}) {
    double best_cutoff = 0, best = INFINITY;
    for (double cutoff : {4.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 27.0}) {
      const Rmse r = offline_rmse(fps, cutoff);
      std::printf("fps %3.0f cutoff %4.1f Hz: raw %.3f deg, smoothed %.3f deg\n", fps, cutoff,
                  r.raw, r.smoothed);
      if (r.smoothed < best) {
        best = r.smoothed;
        best_cutoff = cutoff;
      }
    }
    const Rmse chosen = offline_rmse(fps, kAngleSmoothingCutoffHz);
    const Rmse paper = offline_rmse(fps, csaps_cutoff_hz(0.8, fps));
    std::printf(
        "fps %3.0f: best %.0f Hz (%.3f deg); chosen %.1f Hz %.3f deg; paper's p=0.8 "
        "(%.1f Hz) %.3f deg; raw %.3f deg\n",
        fps, best_cutoff, best, kAngleSmoothingCutoffHz, chosen.smoothed, csaps_cutoff_hz(0.8, fps),
        paper.smoothed, chosen.raw);
    EXPECT_LT(chosen.smoothed, 1.1 * best) << fps;
    EXPECT_LT(chosen.smoothed, 0.6 * chosen.raw) << fps;
    EXPECT_LT(chosen.smoothed, paper.smoothed) << fps;
  }
}

TEST(SmoothingAccuracy, LiveLagCostsLittleAgainstOffline) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  const double fps = 120;
  const double offline = offline_rmse(fps, kAngleSmoothingCutoffHz).smoothed;
  for (int lag : {0, 3, 6, 9, 12, 18, 24}) {
    std::printf("lag %2d frames (%5.1f ms): live %.3f deg vs offline %.3f deg\n", lag,
                1e3 * lag / fps, causal_rmse(fps, kAngleSmoothingCutoffHz, lag), offline);
  }
  const int lag = live_smoothing_lag_frames(fps);
  EXPECT_LT(causal_rmse(fps, kAngleSmoothingCutoffHz, lag), 1.05 * offline);
  EXPECT_GT(causal_rmse(fps, kAngleSmoothingCutoffHz, 0), 1.2 * offline);  // the lag is needed
}

}  // namespace
}  // namespace stridecam
