// The anatomical range of each joint, in the contract's joint angles
// (shared/docs/contract.md section 1: hip = thigh + trunk, flexion +;
// knee = thigh - shank, flexion +; ankle = foot - shank - 90, dorsiflexion +).
// The tracker's search never proposes a pose outside it, and a frame whose
// output joints fall outside it is output as invalid, never clamped.
// Sources and the measured truth ranges: docs/design/tracking.md.
#pragma once

#include "algo/body/body_angles.hpp"

namespace stridecam {

struct RangeOfMotion {
  // Hip from the trunk line (the pelvis shows no landmark): flexion to 130
  // (the passive limit; running peaks near 60), extension to 50 (passive
  // 10-30 from the pelvis, plus pelvic tilt and the lumbar spine between it
  // and the trunk line). Dev truth reaches -33; at -40 the mirrored facing
  // won model generation on two dev clips.
  float hip_min_deg = -50, hip_max_deg = 130;
  // Knee flexion 0-150 (passive flexion ends near 150), 8 degrees of
  // hyperextension for measurement noise (dev truth: -5 to 121). At 160 a
  // shank folded onto its thigh held a leg on a dev clip.
  float knee_min_deg = -8, knee_max_deg = 150;
  float ankle_min_deg = -60, ankle_max_deg = 45;  // plantarflexion -, dorsiflexion +
};

inline bool within_range(float deg, float lo, float hi) {
  return deg >= lo && deg <= hi;  // false for NaN
}

inline bool within_range_of_motion(const JointAngles& j, const RangeOfMotion& r) {
  for (int side = 0; side < 2; ++side) {
    if (!within_range(j.hip_deg[side], r.hip_min_deg, r.hip_max_deg) ||
        !within_range(j.knee_deg[side], r.knee_min_deg, r.knee_max_deg) ||
        !within_range(j.ankle_deg[side], r.ankle_min_deg, r.ankle_max_deg)) {
      return false;
    }
  }
  return true;
}

}  // namespace stridecam
