#include "algo/track/contract_angles.hpp"

#include <cmath>

namespace stridecam {
namespace {

struct Axis {
  float forward;
  float down;
};

Axis axis_between(Point2f from, Point2f to, float forward_sign) {
  return {forward_sign * (to.x - from.x), to.y - from.y};
}

// atan2 in degrees, in double: glibc's atan2f differs by an ulp between its
// x86-64 and arm64 builds (the board's angles differed from the host's in 2
// of 380 frames); the double result rounded to float agrees.
float atan2_deg(float y, float x) {
  return static_cast<float>(std::atan2(static_cast<double>(y), static_cast<double>(x)) *
                            (180.0 / 3.14159265358979323846));
}
// 0 when the axis points down, + when its end is ahead; in (-180, 180]
// (atan2 gives -180 for an axis along -0 forward).
float down_angle_deg(Axis a) {
  return wrap_deg(atan2_deg(a.forward, a.down));
}
// 0 when the axis points up, + when its top is ahead.
float up_angle_deg(Axis a) {
  return wrap_deg(atan2_deg(a.forward, -a.down));
}

}  // namespace

SegmentAngles contract_segment_angles(const std::array<Point2f, kLandmarkCount>& p, Facing facing,
                                      bool right_is_model_right) {
  const float sign = facing == Facing::kRight ? 1.0F : -1.0F;
  auto at = [&p](Landmark l) { return p[index_of(l)]; };
  const Point2f r_hip = at(Landmark::kRightHip);
  const Point2f l_hip = at(Landmark::kLeftHip);
  const Point2f hip_mid{0.5F * (r_hip.x + l_hip.x), 0.5F * (r_hip.y + l_hip.y)};
  SegmentAngles a;
  a.trunk_deg = up_angle_deg(axis_between(hip_mid, at(Landmark::kNeck), sign));
  a.pelvis_deg = up_angle_deg(axis_between(hip_mid, at(Landmark::kLumbosacral), sign));
  const Landmark hips[2] = {Landmark::kRightHip, Landmark::kLeftHip};
  const Landmark knees[2] = {Landmark::kRightKnee, Landmark::kLeftKnee};
  const Landmark ankles[2] = {Landmark::kRightAnkle, Landmark::kLeftAnkle};
  const Landmark heels[2] = {Landmark::kRightHeel, Landmark::kLeftHeel};
  const Landmark toes[2] = {Landmark::kRightToe, Landmark::kLeftToe};
  for (int model_side = 0; model_side < 2; ++model_side) {
    const int side = right_is_model_right ? model_side : 1 - model_side;
    a.thigh_deg[side] =
        down_angle_deg(axis_between(at(hips[model_side]), at(knees[model_side]), sign));
    a.shank_deg[side] =
        down_angle_deg(axis_between(at(knees[model_side]), at(ankles[model_side]), sign));
    // Like every segment, a foot reads (-180, 180]: flat +90, toe raised past
    // the vertical (beyond +180) reads from -180 up. Smoothing unwraps first.
    a.foot_deg[side] =
        down_angle_deg(axis_between(at(heels[model_side]), at(toes[model_side]), sign));
  }
  return a;
}

SegmentAngles with_sides_swapped(const SegmentAngles& a) {
  SegmentAngles s = a;
  for (int side = 0; side < 2; ++side) {
    s.thigh_deg[side] = a.thigh_deg[1 - side];
    s.shank_deg[side] = a.shank_deg[1 - side];
    s.foot_deg[side] = a.foot_deg[1 - side];
  }
  return s;
}

}  // namespace stridecam
