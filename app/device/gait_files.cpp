#include "app/device/gait_files.hpp"

#include <cstdio>
#include <string>

#include "app/contract/events_csv.hpp"
#include "app/contract/line_builder.hpp"

namespace stridecam::device {

std::string_view stride_row(std::span<char> buffer, const Stride& s, double session_strike_s) {
  contract::LineBuilder line(buffer);
  line.text(contract::side_code(s.side)).ch(',').fixed(session_strike_s, 6);
  for (double v : {s.stride_time_s, s.contact_time_s, s.flight_time_s, s.step_time_s,
                   s.contact_time_s / s.stride_time_s})
    line.ch(',').fixed(v, 6);
  line.ch('\n');
  return line.overflowed() ? std::string_view{} : line.view();
}

StrideTotals strides_from_csv(std::string_view text) {
  StrideTotals totals;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) break;  // a half-written last row
    const std::string row(text.substr(begin, end - begin));
    begin = end + 1;
    char side = 0;
    Stride s;
    if (std::sscanf(row.c_str(), "%c,%lf,%lf,%lf,%lf,%lf", &side, &s.strike_s, &s.stride_time_s,
                    &s.contact_time_s, &s.flight_time_s, &s.step_time_s) != 6 ||
        (side != 'r' && side != 'l') || !(s.stride_time_s > 0))
      continue;
    s.side = side == 'r' ? kRight : kLeft;
    totals.add(s);
  }
  return totals;
}

}  // namespace stridecam::device
