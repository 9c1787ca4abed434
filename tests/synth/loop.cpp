#include "tests/synth/loop.hpp"

#include <cmath>

namespace stridecam::synth {

Status MotionLoop::configure(const Motion* motion, double blend_s) {
  motion_ = motion;
  blend_s_ = blend_s;
  std::vector<double> strikes;
  for (const GaitEvent& e : motion->events)
    if (e.side == kRight && e.foot_strike && e.time_s >= blend_s &&
        e.time_s <= motion->duration_s())
      strikes.push_back(e.time_s);
  if (strikes.size() < 2)
    return Status::error(StatusCode::kInvalidArgument,
                         "motion '%s' is too short to loop (needs two right foot strikes)",
                         motion->source.c_str());
  t0_ = strikes.front();
  t1_ = strikes.back();
  return Status::ok();
}

double MotionLoop::source_time(double tau) const {
  const double l = period_s();
  return t0_ + (tau - std::floor(tau / l) * l);
}

PointSet MotionLoop::sample(double tau) const {
  const double l = period_s();
  const double u = tau - std::floor(tau / l) * l;
  PointSet a = sample_motion(*motion_, t0_ + u);
  const double into = u - (l - blend_s_);
  if (into <= 0.0) return a;
  // Cross-fade towards the stretch just before t0, which flows into loop time 0.
  const PointSet b = sample_motion(*motion_, t0_ + u - l);
  const double x = into / blend_s_;
  const double w = x * x * (3.0 - 2.0 * x);  // smoothstep: C1 at both ends
  for (int k = 0; k < kNumPoints; ++k)
    a[k] = (1.0 - w) * a[k] + w * b[k];
  return a;
}

std::vector<GaitEvent> MotionLoop::events_between(double from, double to) const {
  std::vector<GaitEvent> out;
  const double l = period_s();
  for (double k = std::floor(from / l); k * l < to; k += 1.0)
    for (const GaitEvent& e : motion_->events) {
      if (e.time_s < t0_ || e.time_s >= t1_) continue;
      const double tau = k * l + (e.time_s - t0_);
      if (tau >= from && tau < to) out.push_back({e.side, e.foot_strike, tau});
    }
  return out;
}

}  // namespace stridecam::synth
