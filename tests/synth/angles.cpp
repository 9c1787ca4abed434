#include "tests/synth/angles.hpp"

#include <cmath>

namespace stridecam::synth {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Segment axis from -> to, 0 when pointing straight down, + when `to` is ahead.
double from_down(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.x(), -d.y()) * kDeg;
}
// Axis 0 when vertical up, + when the top is ahead.
double from_up(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.x(), d.y()) * kDeg;
}

}  // namespace

const char* angle_name(AngleColumn c) {
  static constexpr const char* kNames[kNumAngles] = {
      "trunk",  "pelvis", "r_thigh", "l_thigh", "r_shank", "l_shank", "r_foot",
      "l_foot", "r_hip",  "l_hip",   "r_knee",  "l_knee",  "r_ankle", "l_ankle"};
  return kNames[c];
}

Angles compute_angles(const PointSet& p) {
  Angles a{};
  const Eigen::Vector2d hip_mid = 0.5 * (p[kRHip] + p[kLHip]);
  a[kTrunk] = from_up(hip_mid, p[kNeck]);
  a[kPelvis] = from_up(hip_mid, p[kLumbosacral]);
  for (Side s : {kRight, kLeft}) {
    const double thigh = from_down(p[leg_point(s, kHipOff)], p[leg_point(s, kKneeOff)]);
    const double shank = from_down(p[leg_point(s, kKneeOff)], p[leg_point(s, kAnkleOff)]);
    const double foot = from_down(p[leg_point(s, kHeelOff)], p[leg_point(s, kToeOff)]);
    a[kRThigh + static_cast<int>(s)] = thigh;
    a[kRShank + static_cast<int>(s)] = shank;
    a[kRFoot + static_cast<int>(s)] = foot;
    a[kRHipJoint + static_cast<int>(s)] = thigh + a[kTrunk];
    a[kRKneeJoint + static_cast<int>(s)] = thigh - shank;
    a[kRAnkleJoint + static_cast<int>(s)] = foot - shank - 90.0;
  }
  return a;
}

}  // namespace stridecam::synth
