// The far leg's landmarks posed by its repaired angles (far_leg_repair.hpp):
// knee, ankle, heel and toe placed from the far hip along the repaired thigh,
// shank and foot, with the segment lengths (and the heel's place on the
// foot) this clip's far leg showed in the frames left as tracked. So the gait
// events read the far foot where the repaired angles put it.
#pragma once

#include <cstdint>
#include <span>

#include "algo/gait/tracked_frame.hpp"

namespace stridecam {

// `repaired`: 1 for each frame whose far leg far_leg_repair changed. Returns
// the frames posed (0 when too few frames were left as tracked to measure
// the leg: at least kMinMeasuredFrames).
inline constexpr int kMinMeasuredFrames = 10;
int pose_far_leg(std::span<TrackedFrame> frames, std::span<const std::uint8_t> repaired,
                 Side near_side, Facing facing);

}  // namespace stridecam
