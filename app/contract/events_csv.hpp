// events.csv of the contract: side,event,frame,time_s. analyze gives the
// nearest frame and time_s to 4 decimals; the device, writing while it tracks,
// the frame at or before the event and time_s to 6 decimals, without allocating.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "algo/gait/gait_events.hpp"

namespace stridecam::contract {

inline constexpr std::string_view kEventsCsvHeader = "side,event,frame,time_s\n";

// The `side` and `event` fields.
const char* side_code(Side side);
const char* event_name(GaitEventType type);

// analyze: the whole file, header included.
std::string format_events_csv(std::span<const GaitEvent> events);

// The device: one row into `buffer`, frame and time already session-relative.
// Empty on overflow.
std::string_view format_live_event_row(std::span<char> buffer, const GaitEvent& event,
                                       std::uint64_t frame, double time_s);

}  // namespace stridecam::contract
