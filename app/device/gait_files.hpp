// strides.csv of a recorded session (SessionRecorder): side,foot_strike_s,
// stride_time_s,contact_time_s,flight_time_s,step_time_s,duty_factor — one row
// per stride. Rows are built without allocating (they are written while
// tracking); an interrupted session's summary is rebuilt from this file, so
// the strides survive a crash. events.csv and the summary's stride keys are
// the contract's (app/contract/).
#pragma once

#include <span>
#include <string_view>

#include "algo/gait/stride_totals.hpp"

namespace stridecam::device {

inline constexpr std::string_view kStridesHeader =
    "side,foot_strike_s,stride_time_s,contact_time_s,flight_time_s,step_time_s,duty_factor\n";

// One row; the time already session-relative. Empty on overflow.
std::string_view stride_row(std::span<char> buffer, const Stride& stride, double session_strike_s);

// The strides of a strides.csv file's text (rows that do not parse are skipped).
StrideTotals strides_from_csv(std::string_view text);

}  // namespace stridecam::device
