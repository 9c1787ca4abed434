// A pose of the body model (the paper's equations 1-2): the trunk is
// translated by (tx, ty) and rotated about its centroid; every other segment
// is rotated about its proximal joint, which moves with its parent. Rotations
// are absolute (from the segment's reference orientation, not from its
// parent's), in image coordinates (y down): a positive angle turns +x into +y.
#pragma once

#include <array>

#include "algo/body/body_model.hpp"

namespace stridecam {

struct BodyPose {
  float tx_px = 0;
  float ty_px = 0;
  std::array<float, kBodySegmentCount> rotation_rad{};
  // Per leg chain: how far the foot's joint sits from the shank's ankle.
  std::array<Point2f, 2> ankle_slack_px{};
};

// Every field equal (bit for bit, as floats compare).
inline bool same_pose(const BodyPose& a, const BodyPose& b) {
  if (a.tx_px != b.tx_px || a.ty_px != b.ty_px) return false;
  for (int i = 0; i < kBodySegmentCount; ++i)
    if (a.rotation_rad[i] != b.rotation_rad[i]) return false;
  for (int c = 0; c < 2; ++c)
    if (a.ankle_slack_px[c].x != b.ankle_slack_px[c].x ||
        a.ankle_slack_px[c].y != b.ankle_slack_px[c].y)
      return false;
  return true;
}

// The leg chain a foot belongs to, or -1 for any other segment.
inline int foot_chain(BodySegment segment) {
  return segment == BodySegment::kRightFoot ? 0 : (segment == BodySegment::kLeftFoot ? 1 : -1);
}

// p' = [c -s; s c] p + (tx, ty)
struct Rigid2 {
  float c = 1;
  float s = 0;
  float tx = 0;
  float ty = 0;
  Point2f apply(Point2f p) const { return {c * p.x - s * p.y + tx, s * p.x + c * p.y + ty}; }
};

using SegmentTransforms = std::array<Rigid2, kBodySegmentCount>;

// The model's trunk pivot (its centroid) is passed in: it is constant per model.
SegmentTransforms segment_transforms(const BodyModel& model, Point2f trunk_pivot,
                                     const BodyPose& pose);

// The transforms of one leg chain's segments (proximal first), given its
// parent's (the pelvis's) transform: the leg stage moves only these.
void chain_transforms(const BodyModel& model, const Rigid2& parent, const BodyPose& pose,
                      const BodySegment (&chain)[3], Rigid2 (&out)[3]);

// Landmarks of the posed model, in image pixels.
std::array<Point2f, kLandmarkCount> posed_landmarks(const BodyModel& model,
                                                    const SegmentTransforms& transforms);

// Exchanges the right and left leg parameters (thigh, shank, foot).
BodyPose with_legs_swapped(const BodyPose& pose);

}  // namespace stridecam
