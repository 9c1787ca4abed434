#include "tests/synth/upper_body.hpp"

#include <cmath>
#include <vector>

namespace stridecam::synth {
namespace {

std::vector<double> right_strikes(const Motion& m) {
  std::vector<double> t;
  for (const GaitEvent& e : m.events)
    if (e.side == kRight && e.foot_strike) t.push_back(e.time_s);
  return t;
}

Eigen::Vector2d from_down(double angle_deg, double length) {  // 0 = down, + = forward
  const double a = angle_deg * M_PI / 180.0;
  return {length * std::sin(a), -length * std::cos(a)};
}

double thigh_deg(const PointSet& p, Side s) {
  const Eigen::Vector2d d = p[leg_point(s, kKneeOff)] - p[leg_point(s, kHipOff)];
  return std::atan2(d.x(), -d.y()) * 180.0 / M_PI;
}

}  // namespace

double stride_phase(const Motion& m, double t) {
  const std::vector<double> s = right_strikes(m);
  if (s.size() < 2) return 0.0;
  const double period = (s.back() - s.front()) / static_cast<double>(s.size() - 1);
  double u;
  if (t < s.front()) {
    u = (t - s.front()) / period;
  } else if (t >= s.back()) {
    u = (t - s.back()) / period;
  } else {
    std::size_t k = 0;
    while (k + 1 < s.size() && s[k + 1] <= t)
      ++k;
    u = (t - s[k]) / (s[k + 1] - s[k]);
  }
  return u - std::floor(u);
}

double estimate_belt_speed(const Motion& m) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < m.events.size(); ++i) {
    const GaitEvent& strike = m.events[i];
    if (!strike.foot_strike) continue;
    for (std::size_t j = i + 1; j < m.events.size(); ++j) {
      const GaitEvent& off = m.events[j];
      if (off.side != strike.side || off.foot_strike) continue;
      const double t0 = strike.time_s + 0.25 * (off.time_s - strike.time_s);
      const double t1 = strike.time_s + 0.75 * (off.time_s - strike.time_s);
      // The sole point on the belt (heel or toe tip, whichever is lower at
      // mid-contact) moves with the belt.
      const PointSet mid = sample_motion(m, 0.5 * (t0 + t1));
      const Point heel = leg_point(strike.side, kHeelOff), toe = leg_point(strike.side, kToeOff);
      const Point on_belt = mid[heel].y() < mid[toe].y() ? heel : toe;
      const double dx = sample_motion(m, t1)[on_belt].x() - sample_motion(m, t0)[on_belt].x();
      sum += -dx / (t1 - t0);
      ++count;
      break;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

void synthesize_upper_body(Motion* m) {
  const double scale = m->subject_height_m / 1.81;
  // Hip-joint midpoint to the base of the head (chin height): Winter's
  // greater trochanter (0.530 H) to chin (0.870 H), 0.340 H, so the rendered
  // runner has the stature of the subject whose real legs (hip joints at
  // 0.527 H) are Winter's: a model of published proportions must fit both
  // his trunk and his legs (docs/experiments.md, "Generator").
  const double trunk_len = 0.615 * scale;
  const double upper_arm = 0.30 * scale;  // shoulder to elbow
  const double forearm = 0.26 * scale;    // elbow to wrist
  const double lean_deg = 7.0;            // mean forward lean of a runner at 3.5 m/s
  const double lean_osc_deg = 2.0;        // oscillates twice per stride
  const double arm_gain = 0.7;            // arm swing relative to the opposite thigh
  double mean_thigh[2] = {0.0, 0.0};
  for (const PointSet& p : m->frames)
    for (Side s : {kRight, kLeft})
      mean_thigh[s] += thigh_deg(p, s);
  for (double& v : mean_thigh)
    v /= static_cast<double>(m->frames.size());

  for (std::size_t i = 0; i < m->frames.size(); ++i) {
    PointSet& p = m->frames[i];
    const double t = static_cast<double>(i) / m->rate_hz;
    const double phase = stride_phase(*m, t);
    const Eigen::Vector2d hip_mid = 0.5 * (p[kRHip] + p[kLHip]);
    // Forward lean peaks in mid-stance of each step (step phase 0.4).
    const double step = 2.0 * phase - std::floor(2.0 * phase);
    const double trunk = lean_deg + lean_osc_deg * std::cos(2.0 * M_PI * (step - 0.4));
    const double tr = trunk * M_PI / 180.0;
    const Eigen::Vector2d up(std::sin(tr), std::cos(tr));
    if (!m->has_lumbosacral) {
      // L5/S1 sits behind and above the hip joints; it tilts with the trunk.
      const Eigen::Vector2d fwd(up.y(), -up.x());
      p[kLumbosacral] = hip_mid + 0.11 * scale * up - 0.07 * scale * fwd;
    }
    p[kNeck] = hip_mid + trunk_len * up;
    const double head = 0.4 * trunk * M_PI / 180.0;  // the head stays more upright
    p[kHead] = p[kNeck] + 0.11 * scale * Eigen::Vector2d(std::sin(head), std::cos(head));
    const Eigen::Vector2d shoulder = hip_mid + 0.86 * trunk_len * up;
    for (Side s : {kRight, kLeft}) {
      const Side other = s == kRight ? kLeft : kRight;
      // Counter-phase: each arm swings with the opposite thigh.
      const double swing = arm_gain * (thigh_deg(p, other) - mean_thigh[other]);
      const double arm = -4.0 + swing;
      const double elbow_flex = 88.0 + 0.35 * swing;
      const int base = s == kRight ? kRShoulder : kLShoulder;
      p[base] = shoulder;
      p[base + 1] = shoulder + from_down(arm, upper_arm);
      p[base + 2] = p[base + 1] + from_down(arm + elbow_flex, forearm);
    }
  }
  m->has_lumbosacral = true;
  m->has_upper_body = true;
}

}  // namespace stridecam::synth
