// angles.csv of the contract: one row per input frame; invalid frames keep
// their row with empty angle and fit fields. Two writers share the columns: analyze
// formats with printf (halves to even on the exact value, "-0.00"), the device
// allocation-free with LineBuilder (halves away from zero, "0.00"); each keeps
// the bytes it has always written.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "algo/body/body_angles.hpp"

namespace stridecam::contract {

// stridecam's angles.csv: the angles, then the frame's fit quality in [0, 1]
// (the tracker's PoseEstimate::fit, 3 decimals).
inline constexpr std::string_view kAnglesCsvHeader =
    "frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,"
    "r_hip,l_hip,r_knee,l_knee,r_ankle,l_ankle,fit\n";
// A file of angles alone (the generator's truth: there is nothing to fit).
inline constexpr std::string_view kAnglesOnlyCsvHeader =
    "frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,"
    "r_hip,l_hip,r_knee,l_knee,r_ankle,l_ankle\n";

// The angle columns after `valid`, in the header's order.
inline constexpr std::size_t kAngleColumns = 14;
std::array<float, kAngleColumns> angle_columns(const SegmentAngles& angles);

inline constexpr std::size_t kAnglesRowCapacity = 256;

// analyze: one row into `out` (with newline); returns its length. `angles` is
// null for a frame without a tracked runner (`fit` is then not written);
// time_s = frame / fps.
std::size_t format_angles_row(char* out, std::size_t capacity, std::int64_t frame, double fps,
                              const SegmentAngles* angles, float fit);

// The device: one row into `buffer`, empty on overflow. `angles` is null for a
// frame without a tracked runner (`fit` is then not written).
std::string_view format_live_angles_row(std::span<char> buffer, std::uint64_t frame, double time_s,
                                        const SegmentAngles* angles, float fit);

}  // namespace stridecam::contract
