#include "algo/gait/fixed_lag_smoother.hpp"

#include <Eigen/LU>

#include "algo/core/check.hpp"
#include "algo/gait/smoothing_spline.hpp"

namespace stridecam {

Status FixedLagSmoother::configure(const FixedLagSmootherConfig& c) {
  if (!(c.sample_rate_hz > 0) || !(c.cutoff_hz > 0) || c.lag_samples < 0 ||
      c.lag_samples > kMaxLag || c.max_gap_samples < 0) {
    return Status::error(StatusCode::kInvalidArgument,
                         "fixed-lag smoother needs a positive rate and cutoff and a lag of 0..%d",
                         kMaxLag);
  }
  const double h = 1.0 / c.sample_rate_hz;
  // Spline <=> Kalman: measurement variance r and white-noise acceleration
  // intensity q with lambda = r / q.
  const double lambda = spline_lambda_for_cutoff(c.cutoff_hz, h);
  r_ = 1.0;
  const double q = r_ / lambda;
  f_ << 1, h, 0, 1;
  q_ << q * h * h * h / 3, q * h * h / 2, q * h * h / 2, q * h;
  lag_ = c.lag_samples;
  max_gap_ = c.max_gap_samples;
  configured_ = true;
  reset();
  return Status::ok();
}

void FixedLagSmoother::reset() {
  count_ = 0;
  gap_ = 0;
  tracking_ = false;
  track_ = -1;
  last_valid_ = -1;
  for (Step& s : ring_)
    s.track = -1;
}

SmoothedSample FixedLagSmoother::push(bool valid, double value) {
  STRIDECAM_CHECK(configured_);
  const std::int64_t k = count_++;
  Step& now = at(k);
  gap_ = valid ? 0 : gap_ + 1;
  if (tracking_ && gap_ > max_gap_) tracking_ = false;
  if (!tracking_ && valid) {
    // Diffuse start: the first sample fixes the position, the slope is unknown.
    tracking_ = true;
    track_ = k;
    now.x_pred << value, 0;
    now.p_pred << 1e6 * r_, 0, 0, 1e12 * r_;
  } else if (tracking_) {
    const Step& prev = at(k - 1);
    now.x_pred = f_ * prev.x_filt;
    now.p_pred = f_ * prev.p_filt * f_.transpose() + q_;
  }
  if (tracking_) {
    now.x_filt = now.x_pred;
    now.p_filt = now.p_pred;
    if (valid) {
      const double s = now.p_pred(0, 0) + r_;
      const Eigen::Vector2d gain = now.p_pred.col(0) / s;
      now.x_filt += gain * (value - now.x_pred(0));
      now.p_filt -= gain * now.p_pred.row(0);
      last_valid_ = k;
    }
  }
  now.track = tracking_ ? track_ : -1;
  now.last_valid = tracking_ ? last_valid_ : -1;
  if (k < lag_) return {};
  const std::int64_t target = k - lag_;
  const Step& aim = at(target);
  if (aim.track < 0) return {};
  // The newest step of the target's track starts the backward pass.
  std::int64_t newest = k;
  while (at(newest).track != aim.track)
    --newest;
  // An invalid target needs a valid sample after it: bridge, never extrapolate.
  if (at(newest).last_valid < target) return {};
  Eigen::Vector2d x_smooth = at(newest).x_filt;
  for (std::int64_t j = newest - 1; j >= target; --j) {
    const Step& s = at(j);
    const Step& next = at(j + 1);
    const Eigen::Matrix2d c = s.p_filt * f_.transpose() * next.p_pred.inverse();
    x_smooth = s.x_filt + c * (x_smooth - next.x_pred);
  }
  return {true, x_smooth(0)};
}

}  // namespace stridecam
