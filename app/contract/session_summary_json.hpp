// The contract's stride keys of a device session's summary.json (the recorder
// writes the session's counters around them).
#pragma once

#include <string>

#include "algo/gait/stride_totals.hpp"

namespace stridecam::contract {

// Without braces: "strides": .., "stride_frequency_hz": .., "cadence_spm",
// "stride_time_s", "contact_time_s", "flight_time_s", "duty_factor",
// "stride_length_m" and "stride_angle_deg" (null: no belt speed on the device),
// "per_side": {"r": .., "l": ..}.
std::string session_stride_summary_json(const StrideTotals& strides);

}  // namespace stridecam::contract
