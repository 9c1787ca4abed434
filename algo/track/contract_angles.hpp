// From a posed model to the contract's segment angles (shared/docs/contract.md
// section 1): every axis is measured between posed landmarks, exactly as the
// contract defines it, in the runner's frame (forward = the facing direction),
// each in (-180, 180].
#pragma once

#include <array>

#include "algo/body/body_angles.hpp"
#include "algo/body/body_model.hpp"

namespace stridecam {

// `landmarks` in image pixels (y down). `right_is_model_right` false means the
// model's right leg is the runner's anatomical left (the resolver's decision).
SegmentAngles contract_segment_angles(const std::array<Point2f, kLandmarkCount>& landmarks,
                                      Facing facing, bool right_is_model_right);

// The same angles with the anatomical sides exchanged: for re-labelling
// frames output before the near leg was known (PoseEstimate::sides_decided).
SegmentAngles with_sides_swapped(const SegmentAngles& angles);

}  // namespace stridecam
