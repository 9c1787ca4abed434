#include "tests/app/analyze/mocap_frames.hpp"

#include <cmath>
#include <numbers>

#include "algo/gait/gait_defaults.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"

namespace stridecam::testing {
namespace {

const MarkerTable& markers() {
  static const MarkerTable table = load_markers(fukuchi_dir() + "/RBDS001runT35_markers.csv");
  return table;
}

float angle_from_down_deg(const PixelPoint& from, const PixelPoint& to) {
  // Image y down; the runner faces +x. 0 = pointing down, + = distal end ahead.
  return static_cast<float>(std::atan2(to.x - from.x, to.y - from.y) * 180.0 / std::numbers::pi);
}

}  // namespace

MocapClip mocap_clip(double first_s, double seconds, double hip_travel_mps) {
  const MarkerTable& m = markers();
  MocapClip clip;
  clip.fps = m.rate_hz;
  clip.px_per_m = 120;
  const double s = clip.px_per_m / 1000.0;  // px per mm
  auto point = [&](const std::string& name, std::size_t i, double shift_mm) {
    // The treadmill sits near X = 2.3 m in the lab frame: put it mid-image.
    return PixelPoint{static_cast<float>(160 + (m.column(name + "_X")[i] - 2300 + shift_mm) * s),
                      static_cast<float>(220 - m.column(name + "_Y")[i] * s)};
  };
  const auto first = static_cast<std::size_t>(first_s * m.rate_hz);
  const auto count = static_cast<std::size_t>(seconds * m.rate_hz);
  for (std::size_t i = first; i < first + count && i < m.frames(); ++i) {
    TrackedFrame f;
    const double shift = hip_travel_mps * 1000.0 * static_cast<double>(i - first) / m.rate_hz;
    f.valid = true;
    f.fit = 1.0F;  // markers: the pose is exact
    for (int side = 0; side < 2; ++side) {
      const std::string p = side == kRight ? "R." : "L.";
      const PixelPoint heel = point(p + "Heel.Bottom", i, shift);
      const PixelPoint ball = point(p + "MT1", i, shift);
      const float u = static_cast<float>(1.0 / kBallOfFootFraction);
      const PixelPoint toe{heel.x + u * (ball.x - heel.x), heel.y + u * (ball.y - heel.y)};
      const PixelPoint hip = point(p + "Thigh.Top.Lateral", i, shift);
      const PixelPoint knee = point(p + "Thigh.Bottom.Lateral", i, shift);
      const PixelPoint ankle = point(p + "Shank.Bottom.Lateral", i, shift);
      const Side sd = static_cast<Side>(side);
      f.joint(side == kRight ? Joint::kRightHeel : Joint::kLeftHeel) = heel;
      f.joint(side == kRight ? Joint::kRightToe : Joint::kLeftToe) = toe;
      f.joint(side == kRight ? Joint::kRightHip : Joint::kLeftHip) = hip;
      f.joint(side == kRight ? Joint::kRightKnee : Joint::kLeftKnee) = knee;
      f.joint(side == kRight ? Joint::kRightAnkle : Joint::kLeftAnkle) = ankle;
      f.angles.thigh_deg[sd] = angle_from_down_deg(hip, knee);
      f.angles.shank_deg[sd] = angle_from_down_deg(knee, ankle);
      f.angles.foot_deg[sd] = angle_from_down_deg(heel, toe);
    }
    // No upper-body markers in the trial: a vertical trunk above the hips.
    const PixelPoint hips{0.5f * (f.joint(Joint::kRightHip).x + f.joint(Joint::kLeftHip).x),
                          0.5f * (f.joint(Joint::kRightHip).y + f.joint(Joint::kLeftHip).y)};
    f.joint(Joint::kNeck) = {hips.x, hips.y - static_cast<float>(0.5 * clip.px_per_m)};
    f.joint(Joint::kLumbosacral) = {hips.x, hips.y - static_cast<float>(0.1 * clip.px_per_m)};
    if (std::isnan(f.joint(Joint::kRightHeel).x) || std::isnan(f.joint(Joint::kLeftHeel).x) ||
        std::isnan(f.joint(Joint::kRightToe).x) || std::isnan(f.joint(Joint::kLeftToe).x)) {
      f = TrackedFrame{};  // a marker not seen: an untracked frame
    }
    clip.frames.push_back(f);
  }
  return clip;
}

}  // namespace stridecam::testing
