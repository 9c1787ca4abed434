// events.csv of the contract: side,event,frame,time_s; time_s is sub-frame,
// frame is the nearest frame.
#pragma once

#include <span>
#include <string>

#include "algo/gait/gait_events.hpp"

namespace stridecam {

inline constexpr const char* kEventsCsvHeader = "side,event,frame,time_s\n";

std::string format_events_csv(std::span<const GaitEvent> events);

}  // namespace stridecam
