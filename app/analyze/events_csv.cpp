#include "app/analyze/events_csv.hpp"

#include <cmath>
#include <cstdio>

namespace stridecam {

std::string format_events_csv(std::span<const GaitEvent> events) {
  std::string out = kEventsCsvHeader;
  char row[96];
  for (const GaitEvent& e : events) {
    const int n = std::snprintf(row, sizeof row, "%s,%s,%lld,%.4f\n", e.side == kRight ? "r" : "l",
                                e.type == GaitEventType::kFootStrike ? "foot_strike" : "toe_off",
                                static_cast<long long>(std::llround(e.frame)), e.time_s);
    out.append(row, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace stridecam
