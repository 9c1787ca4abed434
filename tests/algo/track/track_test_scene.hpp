// What the tracking tests share: the processing size they draw at and the
// model they draw (published proportions, 118 px tall, feet on the belt
// rows 160-172 below the hip).
#pragma once

#include "algo/body/body_model.hpp"
#include "algo/body/proportional_model.hpp"

namespace stridecam::track_test {

inline constexpr int kWidth = 320;
inline constexpr int kHeight = 180;
inline constexpr float kRad = 0.017453292F;
inline constexpr BodySegment kAll[] = {BodySegment::kTrunk,      BodySegment::kPelvis,
                                       BodySegment::kRightThigh, BodySegment::kLeftThigh,
                                       BodySegment::kRightShank, BodySegment::kLeftShank,
                                       BodySegment::kRightFoot,  BodySegment::kLeftFoot};

inline BodyModel test_model(Facing facing = Facing::kRight) {
  ProportionalModelSpec spec;
  spec.stature_px = 118;
  spec.facing = facing;
  spec.floor_below_hip_px = {160, 172};
  spec.width_px = kWidth;
  spec.height_px = kHeight;
  return proportional_body_model(spec);
}

}  // namespace stridecam::track_test
