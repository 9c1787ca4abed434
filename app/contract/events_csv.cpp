#include "app/contract/events_csv.hpp"

#include <cmath>
#include <cstdio>

#include "app/contract/line_builder.hpp"

namespace stridecam::contract {

const char* side_code(Side side) {
  return side == kRight ? "r" : "l";
}

const char* event_name(GaitEventType type) {
  return type == GaitEventType::kFootStrike ? "foot_strike" : "toe_off";
}

std::string format_events_csv(std::span<const GaitEvent> events) {
  std::string out(kEventsCsvHeader);
  char row[96];
  for (const GaitEvent& e : events) {
    const int n =
        std::snprintf(row, sizeof row, "%s,%s,%lld,%.4f\n", side_code(e.side), event_name(e.type),
                      static_cast<long long>(std::llround(e.frame)), e.time_s);
    out.append(row, static_cast<std::size_t>(n));
  }
  return out;
}

std::string_view format_live_event_row(std::span<char> buffer, const GaitEvent& event,
                                       std::uint64_t frame, double time_s) {
  LineBuilder line(buffer);
  line.text(side_code(event.side)).ch(',').text(event_name(event.type)).ch(',');
  line.u64(frame).ch(',').fixed(time_s, 6).ch('\n');
  return line.overflowed() ? std::string_view{} : line.view();
}

}  // namespace stridecam::contract
