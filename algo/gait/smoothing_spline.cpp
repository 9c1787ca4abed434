#include "algo/gait/smoothing_spline.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "algo/gait/banded_solver.hpp"

namespace stridecam {

double spline_lambda_for_cutoff(double cutoff_hz, double sample_interval_s) {
  const double w = 2.0 * std::numbers::pi * cutoff_hz;
  return 1.0 / (sample_interval_s * w * w * w * w);
}

double csaps_cutoff_hz(double csaps_p, double fps) {
  const double lambda_frames = (1.0 - csaps_p) / csaps_p;
  const double w_rad_per_frame = std::pow(lambda_frames, -0.25);
  return w_rad_per_frame / (2.0 * std::numbers::pi) * fps;
}

Status SmoothingSpline::fit(std::span<const double> t_s, std::span<const double> y,
                            double lambda_s3) {
  const std::size_t n = t_s.size();
  if (n == 0 || y.size() != n || !(lambda_s3 >= 0)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "smoothing spline needs matching, non-empty samples");
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(t_s[i] > t_s[i - 1])) {
      return Status::error(StatusCode::kInvalidArgument,
                           "smoothing spline sample times must increase");
    }
  }
  t_.assign(t_s.begin(), t_s.end());
  g_.assign(y.begin(), y.end());
  gamma_.assign(n, 0.0);
  if (n < 3) return Status::ok();  // a point or a line: nothing to smooth

  // Interior unknowns j = 1..n-2 (Green & Silverman 1994, section 2.3).
  const std::size_t m = n - 2;
  Eigen::VectorXd h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i)
    h[static_cast<Eigen::Index>(i)] = t_s[i + 1] - t_s[i];
  // Q (n x m) has column j with entries at rows j, j+1, j+2.
  auto q = [&](std::size_t col, int row_offset) {
    const double h0 = h[static_cast<Eigen::Index>(col)];
    const double h1 = h[static_cast<Eigen::Index>(col + 1)];
    if (row_offset == 0) return 1.0 / h0;
    if (row_offset == 1) return -1.0 / h0 - 1.0 / h1;
    return 1.0 / h1;
  };
  // A = R + lambda Q^T Q, symmetric with two sub-diagonals.
  BandedSpdMatrix a(static_cast<Eigen::Index>(m), 2);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(m));
  for (std::size_t j = 0; j < m; ++j) {
    const double h0 = h[static_cast<Eigen::Index>(j)];
    const double h1 = h[static_cast<Eigen::Index>(j + 1)];
    const auto jj = static_cast<Eigen::Index>(j);
    const double q0 = q(j, 0), q1 = q(j, 1), q2 = q(j, 2);
    a.at(jj, 0) = (h0 + h1) / 3.0 + lambda_s3 * (q0 * q0 + q1 * q1 + q2 * q2);
    if (j >= 1) {
      // column j-1 has rows j-1, j, j+1; column j rows j, j+1, j+2: overlap j, j+1.
      a.at(jj, 1) = h0 / 6.0 + lambda_s3 * (q(j - 1, 1) * q0 + q(j - 1, 2) * q1);
    }
    if (j >= 2) a.at(jj, 2) = lambda_s3 * (q(j - 2, 2) * q0);
    rhs[jj] = q0 * y[j] + q1 * y[j + 1] + q2 * y[j + 2];
  }
  STRIDECAM_RETURN_IF_ERROR(a.factorize());
  a.solve_in_place(rhs);
  for (std::size_t j = 0; j < m; ++j)
    gamma_[j + 1] = rhs[static_cast<Eigen::Index>(j)];
  // g = y - lambda Q gamma
  for (std::size_t j = 0; j < m; ++j) {
    const double gj = rhs[static_cast<Eigen::Index>(j)];
    g_[j] -= lambda_s3 * q(j, 0) * gj;
    g_[j + 1] -= lambda_s3 * q(j, 1) * gj;
    g_[j + 2] -= lambda_s3 * q(j, 2) * gj;
  }
  return Status::ok();
}

double SmoothingSpline::operator()(double t) const {
  const std::size_t n = t_.size();
  if (n == 1) return g_[0];
  if (t <= t_.front()) {
    const double h = t_[1] - t_[0];
    const double slope = (g_[1] - g_[0]) / h - h / 6.0 * gamma_[1];
    return g_[0] + slope * (t - t_[0]);
  }
  if (t >= t_.back()) {
    const double h = t_[n - 1] - t_[n - 2];
    const double slope = (g_[n - 1] - g_[n - 2]) / h + h / 6.0 * gamma_[n - 2];
    return g_[n - 1] + slope * (t - t_[n - 1]);
  }
  const auto upper = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i];
  const double a = t - t_[i], b = t_[i + 1] - t;
  return (a * g_[i + 1] + b * g_[i]) / h -
         a * b / 6.0 * ((1.0 + a / h) * gamma_[i + 1] + (1.0 + b / h) * gamma_[i]);
}

}  // namespace stridecam
