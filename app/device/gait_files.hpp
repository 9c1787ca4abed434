// The gait part of a recorded session (SessionRecorder):
//
//   events.csv    side,event,frame,time_s — the contract's events.csv (frame
//                 at or before the event, time_s sub-frame, from session start)
//   strides.csv   side,foot_strike_s,stride_time_s,contact_time_s,
//                 flight_time_s,step_time_s,duty_factor — one row per stride
//
// Rows are built without allocating (they are written while tracking); the
// summary's gait keys are formatted at commit, or from strides.csv when an
// interrupted session is recovered, so the strides survive a crash.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "algo/gait/gait_events.hpp"
#include "algo/gait/stride_totals.hpp"

namespace stridecam::device {

inline constexpr std::string_view kGaitEventsHeader = "side,event,frame,time_s\n";
inline constexpr std::string_view kStridesHeader =
    "side,foot_strike_s,stride_time_s,contact_time_s,flight_time_s,step_time_s,duty_factor\n";

// One row each; times already session-relative. Empty on overflow.
std::string_view gait_event_row(std::span<char> buffer, const GaitEvent& event, std::uint64_t frame,
                                double session_time_s);
std::string_view stride_row(std::span<char> buffer, const Stride& stride, double session_strike_s);

// The strides of a strides.csv file's text (rows that do not parse are skipped).
StrideTotals strides_from_csv(std::string_view text);

// The contract summary's gait keys, without braces: "strides": .., "stride_frequency_hz": ..,
// "cadence_spm", "stride_time_s", "contact_time_s", "flight_time_s", "duty_factor",
// "stride_length_m" (null: no belt speed on the device), "per_side": {"r": .., "l": ..}.
std::string gait_summary_json(const StrideTotals& strides);

}  // namespace stridecam::device
