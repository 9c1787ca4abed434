#include "algo/track/body_pose.hpp"

#include <utility>

#include "algo/track/fast_trig.hpp"

namespace stridecam {
namespace {

// A foot's joint, placed by its parent, moved by its chain's slack.
Point2f with_ankle_slack(Point2f joint, BodySegment segment, const BodyPose& pose) {
  const int chain = foot_chain(segment);
  if (chain < 0) return joint;
  return {joint.x + pose.ankle_slack_px[chain].x, joint.y + pose.ankle_slack_px[chain].y};
}

}  // namespace

SegmentTransforms segment_transforms(const BodyModel& model, Point2f trunk_pivot,
                                     const BodyPose& pose) {
  SegmentTransforms t;
  // Parents come before children in BodySegment order.
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const auto segment = static_cast<BodySegment>(i);
    Rigid2& r = t[i];
    sin_cos(pose.rotation_rad[i], &r.s, &r.c);
    const int parent = parent_segment(segment);
    Point2f pivot;
    Point2f moved_pivot;
    if (parent < 0) {
      pivot = trunk_pivot;
      moved_pivot = {trunk_pivot.x + pose.tx_px, trunk_pivot.y + pose.ty_px};
    } else {
      pivot = landmark(model, pivot_landmark(segment));
      moved_pivot = with_ankle_slack(t[parent].apply(pivot), segment, pose);
    }
    r.tx = moved_pivot.x - (r.c * pivot.x - r.s * pivot.y);
    r.ty = moved_pivot.y - (r.s * pivot.x + r.c * pivot.y);
  }
  return t;
}

void chain_transforms(const BodyModel& model, const Rigid2& parent, const BodyPose& pose,
                      const BodySegment (&chain)[3], Rigid2 (&out)[3]) {
  const Rigid2* up = &parent;
  for (int k = 0; k < 3; ++k) {
    Rigid2& r = out[k];
    sin_cos(pose.rotation_rad[index_of(chain[k])], &r.s, &r.c);
    const Point2f pivot = landmark(model, pivot_landmark(chain[k]));
    const Point2f moved_pivot = with_ankle_slack(up->apply(pivot), chain[k], pose);
    r.tx = moved_pivot.x - (r.c * pivot.x - r.s * pivot.y);
    r.ty = moved_pivot.y - (r.s * pivot.x + r.c * pivot.y);
    up = &r;
  }
}

std::array<Point2f, kLandmarkCount> posed_landmarks(const BodyModel& model,
                                                    const SegmentTransforms& transforms) {
  std::array<Point2f, kLandmarkCount> out;
  for (int i = 0; i < kLandmarkCount; ++i) {
    const auto l = static_cast<Landmark>(i);
    out[i] = transforms[index_of(landmark_owner(l))].apply(model.landmarks[i]);
  }
  return out;
}

BodyPose with_legs_swapped(const BodyPose& pose) {
  BodyPose out = pose;
  const std::pair<BodySegment, BodySegment> pairs[] = {
      {BodySegment::kRightThigh, BodySegment::kLeftThigh},
      {BodySegment::kRightShank, BodySegment::kLeftShank},
      {BodySegment::kRightFoot, BodySegment::kLeftFoot}};
  for (const auto& [r, l] : pairs) {
    out.rotation_rad[index_of(r)] = pose.rotation_rad[index_of(l)];
    out.rotation_rad[index_of(l)] = pose.rotation_rad[index_of(r)];
  }
  out.ankle_slack_px = {pose.ankle_slack_px[1], pose.ankle_slack_px[0]};
  return out;
}

}  // namespace stridecam
