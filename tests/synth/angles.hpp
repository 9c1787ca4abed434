// Truth angles in the contract's conventions (docs/contract.md section 1),
// computed from exactly the segment axes the renderer draws.
#pragma once

#include <array>

#include "tests/synth/motion.hpp"

namespace stridecam::synth {

enum AngleColumn : int {
  kTrunk,
  kPelvis,
  kRThigh,
  kLThigh,
  kRShank,
  kLShank,
  kRFoot,
  kLFoot,
  kRHipJoint,
  kLHipJoint,
  kRKneeJoint,
  kLKneeJoint,
  kRAnkleJoint,
  kLAnkleJoint,
  kNumAngles
};
using Angles = std::array<double, kNumAngles>;

// Column names in the contract's order (after frame,time_s,valid).
const char* angle_name(AngleColumn c);

Angles compute_angles(const PointSet& p);

}  // namespace stridecam::synth
