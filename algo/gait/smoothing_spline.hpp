// Cubic smoothing spline (Reinsch): the curve f minimising
//   sum_i (y_i - f(t_i))^2 + lambda * integral f''(t)^2 dt
// over samples at arbitrary increasing times, solved as one pentadiagonal
// (banded) system. Gaps in the samples are bridged by the fitted cubic, which
// is how occluded frames are filled ("curve fitting" in Ferryanto et al. 2022).
//
// MATLAB's csaps(x, y, p) minimises p*sum(...) + (1-p)*integral(...), so its p
// is lambda = (1 - p) / p in the units of x. For uniform samples h seconds
// apart the spline is a low-pass filter with gain 1 / (1 + lambda*h*w^4); it
// is parameterised here by the frequency where that gain is 1/2, which does
// not depend on the frame rate. The paper's p = 0.8 on frame numbers is
// lambda = 0.25 frames^3, a half-gain frequency of 0.2251 * fps.
#pragma once

#include <span>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam {

// lambda (s^3) for samples h seconds apart whose half-gain frequency is cutoff_hz.
double spline_lambda_for_cutoff(double cutoff_hz, double sample_interval_s);
// Half-gain frequency of MATLAB csaps(frame_numbers, y, p) at fps.
double csaps_cutoff_hz(double csaps_p, double fps);

// Offline analysis: allocation happens in fit(); evaluation does not allocate.
class SmoothingSpline {
 public:
  // t_s strictly increasing, same length as y, at least one sample.
  Status fit(std::span<const double> t_s, std::span<const double> y, double lambda_s3);

  // The fitted curve; linear beyond the first and last knot (natural spline).
  double operator()(double t_s) const;
  double value_at_knot(std::size_t i) const { return g_[i]; }
  std::size_t knots() const { return t_.size(); }

 private:
  std::vector<double> t_;
  std::vector<double> g_;      // fitted values at the knots
  std::vector<double> gamma_;  // second derivatives at the knots (0 at both ends)
};

}  // namespace stridecam
