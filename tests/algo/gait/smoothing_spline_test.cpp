#include "algo/gait/smoothing_spline.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "algo/gait/series_smoother.hpp"

namespace stridecam {
namespace {

// The spline's values at the knots minimise |y - g|^2 + lambda g^T K g with
// K = Q R^-1 Q^T (Green & Silverman 1994, theorem 2.1): solved densely here.
std::vector<double> dense_reference(const std::vector<double>& t, const std::vector<double>& y,
                                    double lambda) {
  const auto n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, n - 2);
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n - 2, n - 2);
  for (Eigen::Index j = 0; j < n - 2; ++j) {
    const double h0 = t[j + 1] - t[j], h1 = t[j + 2] - t[j + 1];
    q(j, j) = 1 / h0;
    q(j + 1, j) = -1 / h0 - 1 / h1;
    q(j + 2, j) = 1 / h1;
    r(j, j) = (h0 + h1) / 3;
    if (j + 1 < n - 2) r(j, j + 1) = r(j + 1, j) = h1 / 6;
  }
  const Eigen::MatrixXd k = q * r.inverse() * q.transpose();
  const Eigen::VectorXd yy = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
  const Eigen::VectorXd g = (Eigen::MatrixXd::Identity(n, n) + lambda * k).ldlt().solve(yy);
  return {g.data(), g.data() + n};
}

TEST(SmoothingSpline, BandedSolveEqualsTheDenseNormalEquations) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(0.005, 0.02), noise(-1, 1);
  std::vector<double> t{0}, y;
  for (int i = 1; i < 60; ++i)
    t.push_back(t.back() + step(rng));  // irregular spacing, like frames with gaps
  for (double ti : t)
    y.push_back(std::sin(9 * ti) + 0.2 * noise(rng));
  for (double lambda : {1e-8, 1e-6, 1e-4}) {
    SmoothingSpline s;
    ASSERT_TRUE(s.fit(t, y, lambda).is_ok());
    const auto ref = dense_reference(t, y, lambda);
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(s.value_at_knot(i), ref[i], 1e-9) << "lambda " << lambda << " knot " << i;
      EXPECT_NEAR(s(t[i]), ref[i], 1e-9);
    }
  }
}

TEST(SmoothingSpline, StraightLinesPassUnchanged) {
  std::vector<double> t, y;
  for (int i = 0; i < 40; ++i) {
    t.push_back(i * 0.01 + (i % 3) * 0.002);
    y.push_back(3 - 2 * t.back());
  }
  SmoothingSpline s;
  ASSERT_TRUE(s.fit(t, y, 1.0).is_ok());
  for (double x : {0.0, 0.123, 0.25, 0.39, 0.5})  // 0.5: linear beyond the last knot
    EXPECT_NEAR(s(x), 3 - 2 * x, 1e-9);
}

double gain_at(double frequency_hz, double cutoff_hz, double fps) {
  std::vector<double> t, y;
  for (int i = 0; i < 4000; ++i) {
    t.push_back(i / fps);
    y.push_back(std::sin(2 * std::numbers::pi * frequency_hz * t.back()));
  }
  SmoothingSpline s;
  EXPECT_TRUE(s.fit(t, y, spline_lambda_for_cutoff(cutoff_hz, 1 / fps)).is_ok());
  double num = 0, den = 0;  // projection onto the input, away from the ends
  for (int i = 1000; i < 3000; ++i) {
    num += s.value_at_knot(static_cast<std::size_t>(i)) * y[static_cast<std::size_t>(i)];
    den += y[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i)];
  }
  return num / den;
}

TEST(SmoothingSpline, HalfGainAtTheCutoffAtAnyFrameRate) {
  for (double fps : {60.0, 120.0, 240.0}) {
    EXPECT_NEAR(gain_at(12, 12, fps), 0.5, 0.02) << fps;
    EXPECT_NEAR(gain_at(3, 12, fps), 1 / (1 + std::pow(3.0 / 12, 4)), 0.01) << fps;
    EXPECT_LT(gain_at(24, 12, fps), 0.1) << fps;
  }
}

TEST(SmoothingSpline, MatlabCsapsPOnFrameNumbersIsTheSameFit) {
  // csaps(frames, y, 0.8) minimises 0.8*sum(..) + 0.2*integral(..) over
  // frame numbers: lambda = 0.25 frames^3, the same curve as the cutoff form.
  const double fps = 120, p = 0.8;
  EXPECT_NEAR(csaps_cutoff_hz(p, fps), 27.01, 0.01);
  std::vector<double> frames, seconds, y;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 2);
  for (int i = 0; i < 300; ++i) {
    frames.push_back(i);
    seconds.push_back(i / fps);
    y.push_back(30 * std::sin(2 * std::numbers::pi * 1.43 * i / fps) + noise(rng));
  }
  SmoothingSpline by_frame, by_time;
  ASSERT_TRUE(by_frame.fit(frames, y, (1 - p) / p).is_ok());
  ASSERT_TRUE(
      by_time.fit(seconds, y, spline_lambda_for_cutoff(csaps_cutoff_hz(p, fps), 1 / fps)).is_ok());
  for (std::size_t i = 0; i < y.size(); ++i)
    EXPECT_NEAR(by_frame.value_at_knot(i), by_time.value_at_knot(i), 1e-9);
}

TEST(SmoothingSpline, RejectsUnusableSamples) {
  SmoothingSpline s;
  EXPECT_FALSE(s.fit(std::vector<double>{}, std::vector<double>{}, 1).is_ok());
  EXPECT_FALSE(s.fit(std::vector<double>{0, 0}, std::vector<double>{1, 2}, 1).is_ok());
  EXPECT_FALSE(s.fit(std::vector<double>{0, 1}, std::vector<double>{1}, 1).is_ok());
  ASSERT_TRUE(s.fit(std::vector<double>{0.5}, std::vector<double>{7}, 1).is_ok());
  EXPECT_EQ(s(3.0), 7.0);
}

TEST(SeriesSmoother, FillsShortGapsAndLeavesLongOnesEmpty) {
  const double fps = 120;
  const std::size_t n = 600;
  std::vector<double> truth(n), values(n);
  std::vector<std::uint8_t> valid(n, 1);
  for (std::size_t i = 0; i < n; ++i)
    truth[i] = values[i] = 40 * std::sin(2 * std::numbers::pi * 1.4 * static_cast<double>(i) / fps);
  for (std::size_t i = 100; i < 106; ++i)
    valid[i] = 0;  // 50 ms occlusion: filled
  for (std::size_t i = 300; i < 360; ++i)
    valid[i] = 0;  // 0.5 s lost: stays empty
  for (std::size_t i = 0; i < n; ++i)
    if (!valid[i]) values[i] = 999;  // must not be read
  std::vector<double> out(n);
  std::vector<std::uint8_t> out_valid(n);
  ASSERT_TRUE(smooth_series(values, valid, {fps, 12, 0.1}, out, out_valid).is_ok());
  for (std::size_t i = 100; i < 106; ++i) {
    EXPECT_TRUE(out_valid[i]);
    EXPECT_NEAR(out[i], truth[i], 0.3) << i;
  }
  for (std::size_t i = 300; i < 360; ++i)
    EXPECT_FALSE(out_valid[i]) << i;
  EXPECT_TRUE(out_valid[299]);
  EXPECT_TRUE(out_valid[360]);
}

TEST(SeriesSmoother, UnwrapRemovesFullTurns) {
  std::vector<double> v = {170, 178, -176, -170, 0, -165};
  std::vector<std::uint8_t> valid = {1, 1, 1, 1, 0, 1};
  unwrap_degrees(v, valid);
  EXPECT_DOUBLE_EQ(v[2], 184);
  EXPECT_DOUBLE_EQ(v[3], 190);
  EXPECT_DOUBLE_EQ(v[5], 195);
}

// An angle swinging across +-180 (a toe raised past the vertical), given
// wrapped: smoothed continuous through the wrap (the spline of the raw
// numbers would cut through 0) and returned wrapped to (-180, 180].
TEST(SeriesSmoother, AnglesAreSmoothedAcrossTheWrapAndWrappedBack) {
  const std::size_t n = 360;
  std::vector<double> truth(n), wrapped(n), out(n);
  std::vector<std::uint8_t> valid(n, 1), out_valid(n);
  for (std::size_t i = 0; i < n; ++i) {
    truth[i] = 175 + 15 * std::sin(2 * std::numbers::pi * 1.4 * static_cast<double>(i) / 120);
    wrapped[i] = truth[i] > 180 ? truth[i] - 360 : truth[i];
  }
  valid[200] = 0;  // a gap inside the track
  ASSERT_TRUE(smooth_angle_series_deg(wrapped, valid, {120, 12, 0.1}, out, out_valid).is_ok());
  int crossings = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_TRUE(out_valid[i]) << i;
    EXPECT_GT(out[i], -180.0) << i;
    EXPECT_LE(out[i], 180.0) << i;
    EXPECT_NEAR(std::remainder(out[i] - truth[i], 360.0), 0, 0.3) << i;
    if (i > 0 && std::abs(out[i] - out[i - 1]) > 180) ++crossings;  // a wrap, not a jump
  }
  EXPECT_GT(crossings, 2);  // the series does cross the wrap, and comes out wrapped
}

}  // namespace
}  // namespace stridecam
