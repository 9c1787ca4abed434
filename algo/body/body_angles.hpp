// The contract's angles (shared/docs/contract.md, section 1): eight segment
// angles in the runner's own frame, and the joint angles derived from them.
// Degrees throughout. Sides are anatomical: index 0 = right, 1 = left.
#pragma once

#include "algo/body/angle_wrap.hpp"

namespace stridecam {

enum Side : int { kRight = 0, kLeft = 1 };

struct SegmentAngles {
  float trunk_deg = 0;  // hip midpoint -> neck; + leans forward
  float pelvis_deg = 0;
  float thigh_deg[2] = {};  // hip -> knee; 0 straight down, + knee ahead
  float shank_deg[2] = {};  // knee -> ankle
  float foot_deg[2] = {};   // heel -> toe sole line; +90 flat on the belt
};

// The segment angles as channels, in the contract's column order: trunk,
// pelvis, then right and left thigh, shank and foot.
inline constexpr int kSegmentAngleChannels = 8;
inline float& segment_angle(SegmentAngles& s, int channel) {
  if (channel == 0) return s.trunk_deg;
  if (channel == 1) return s.pelvis_deg;
  float* sides[3] = {s.thigh_deg, s.shank_deg, s.foot_deg};
  return sides[(channel - 2) / 2][(channel - 2) % 2];
}
inline float segment_angle(const SegmentAngles& s, int channel) {
  return segment_angle(const_cast<SegmentAngles&>(s), channel);
}
// Every segment angle wrapped to (-180, 180].
inline void wrap_segment_angles(SegmentAngles& s) {
  for (int c = 0; c < kSegmentAngleChannels; ++c)
    segment_angle(s, c) = wrap_deg(segment_angle(s, c));
}

// What a camera rolled by roll_deg does to a segment angle, undone: + roll_deg
// when the belt sinks towards where the runner faces (the atan of the belt's
// slope, dy/dx with y down, times the facing, +1 right). The image's trunk and
// pelvis angles (axes pointing up) gained the roll and the legs' (axes
// pointing down) lost it; joint angles, differences, never see it.
inline double belt_level_correction_deg(int channel, double roll_deg) {
  return channel < 2 ? -roll_deg : roll_deg;
}
// The segment angles measured from the belt's vertical, wrapped to (-180, 180].
inline void level_segment_angles(SegmentAngles& s, double roll_deg) {
  for (int c = 0; c < kSegmentAngleChannels; ++c) {
    const double levelled = segment_angle(s, c) + belt_level_correction_deg(c, roll_deg);
    segment_angle(s, c) = wrap_deg(static_cast<float>(levelled));
  }
}

struct JointAngles {
  float hip_deg[2] = {};    // thigh + trunk: flexion +
  float knee_deg[2] = {};   // thigh - shank: flexion +
  float ankle_deg[2] = {};  // foot - shank - 90: dorsiflexion +
};

// Each joint wrapped to (-180, 180]: segment angles wrapped on their own
// (a foot at 181 reads -179) still give the joint's one value.
inline JointAngles joint_angles_from(const SegmentAngles& s) {
  JointAngles j;
  for (int side = 0; side < 2; ++side) {
    j.hip_deg[side] = wrap_deg(s.thigh_deg[side] + s.trunk_deg);
    j.knee_deg[side] = wrap_deg(s.thigh_deg[side] - s.shank_deg[side]);
    j.ankle_deg[side] = wrap_deg(s.foot_deg[side] - s.shank_deg[side] - 90.0f);
  }
  return j;
}

}  // namespace stridecam
