#include "algo/gait/far_leg_pose.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stridecam {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

struct Leg {
  Joint hip, knee, ankle, heel, toe;
};

Leg leg_of(int side) {
  const auto at = [side](Joint right) {
    return static_cast<Joint>(static_cast<int>(right) + side);
  };
  return {at(Joint::kRightHip), at(Joint::kRightKnee), at(Joint::kRightAnkle),
          at(Joint::kRightHeel), at(Joint::kRightToe)};
}

// The image direction of a segment at contract angle `deg` (0 down, + ahead).
PixelPoint direction(float deg, float forward_sign) {
  const double a = deg * kDegToRad;
  return {static_cast<float>(forward_sign * std::sin(a)), static_cast<float>(std::cos(a))};
}

float length(PixelPoint a, PixelPoint b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

float median(std::vector<float>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

int pose_far_leg(std::span<TrackedFrame> frames, std::span<const std::uint8_t> repaired,
                 Side near_side, Facing facing) {
  if (repaired.size() != frames.size()) return 0;
  const int far = 1 - near_side;
  const Leg leg = leg_of(far);
  const float sign = facing == Facing::kRight ? 1.0F : -1.0F;
  // The far leg as the tracked frames show it: lengths, and the heel's place
  // from the ankle along the foot (u) and across it (v).
  std::vector<float> thigh, shank, foot, u, v;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const TrackedFrame& f = frames[i];
    if (!f.valid || repaired[i]) continue;
    thigh.push_back(length(f.joint(leg.hip), f.joint(leg.knee)));
    shank.push_back(length(f.joint(leg.knee), f.joint(leg.ankle)));
    foot.push_back(length(f.joint(leg.heel), f.joint(leg.toe)));
    const PixelPoint along = direction(f.angles.foot_deg[far], sign);
    const PixelPoint across{-along.y, along.x};
    const float dx = f.joint(leg.heel).x - f.joint(leg.ankle).x;
    const float dy = f.joint(leg.heel).y - f.joint(leg.ankle).y;
    u.push_back(dx * along.x + dy * along.y);
    v.push_back(dx * across.x + dy * across.y);
  }
  if (static_cast<int>(thigh.size()) < kMinMeasuredFrames) return 0;
  const float thigh_px = median(thigh), shank_px = median(shank), foot_px = median(foot);
  const float heel_u = median(u), heel_v = median(v);
  int posed = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    TrackedFrame& f = frames[i];
    if (!f.valid || !repaired[i]) continue;
    const auto step = [](PixelPoint from, PixelPoint dir, float px) {
      return PixelPoint{from.x + px * dir.x, from.y + px * dir.y};
    };
    const PixelPoint knee =
        step(f.joint(leg.hip), direction(f.angles.thigh_deg[far], sign), thigh_px);
    const PixelPoint ankle = step(knee, direction(f.angles.shank_deg[far], sign), shank_px);
    const PixelPoint along = direction(f.angles.foot_deg[far], sign);
    const PixelPoint across{-along.y, along.x};
    const PixelPoint heel{ankle.x + heel_u * along.x + heel_v * across.x,
                          ankle.y + heel_u * along.y + heel_v * across.y};
    f.joint(leg.knee) = knee;
    f.joint(leg.ankle) = ankle;
    f.joint(leg.heel) = heel;
    f.joint(leg.toe) = step(heel, along, foot_px);
    ++posed;
  }
  return posed;
}

}  // namespace stridecam
