// angles.csv of the contract: one row per input frame; invalid frames keep
// their row with empty angle fields.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "algo/body/body_angles.hpp"

namespace stridecam {

inline constexpr std::string_view kAnglesCsvHeader =
    "frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,"
    "r_hip,l_hip,r_knee,l_knee,r_ankle,l_ankle\n";

// Writes one row into `out` (with newline); returns its length. `angles` is
// null for a frame without a tracked runner.
std::size_t format_angles_row(char* out, std::size_t capacity, std::int64_t frame, double fps,
                              const SegmentAngles* angles);

inline constexpr std::size_t kAnglesRowCapacity = 256;

}  // namespace stridecam
