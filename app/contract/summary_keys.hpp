// The number keys of the contract's summary.json, each with the decimals every
// writer gives it, and the one way a number key is written.
#pragma once

#include <string>
#include <string_view>

namespace stridecam::contract {

struct JsonNumberKey {
  std::string_view name;
  int decimals;
};

inline constexpr JsonNumberKey kFpsKey{"fps", 3};
inline constexpr JsonNumberKey kStrideFrequencyKey{"stride_frequency_hz", 4};
inline constexpr JsonNumberKey kCadenceKey{"cadence_spm", 2};
inline constexpr JsonNumberKey kStrideTimeKey{"stride_time_s", 4};
inline constexpr JsonNumberKey kStrideLengthKey{"stride_length_m", 4};
inline constexpr JsonNumberKey kStepLengthKey{"step_length_m", 4};
inline constexpr JsonNumberKey kStepTimeKey{"step_time_s", 4};
inline constexpr JsonNumberKey kContactTimeKey{"contact_time_s", 4};
inline constexpr JsonNumberKey kFlightTimeKey{"flight_time_s", 4};
inline constexpr JsonNumberKey kDutyFactorKey{"duty_factor", 4};
inline constexpr JsonNumberKey kStrideAngleKey{"stride_angle_deg", 3};
inline constexpr JsonNumberKey kFootStrikeKey{"foot_strike_s", 4};

// Appends `"name": value` with the key's decimals, or `"name": null` when the
// value is unknown (not finite): never a guess.
void append_json_number(std::string& out, const JsonNumberKey& key, double value);

}  // namespace stridecam::contract
