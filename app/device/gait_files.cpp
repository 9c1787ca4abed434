#include "app/device/gait_files.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/device/csv_format.hpp"

namespace stridecam::device {
namespace {

const char* side_name(Side side) {
  return side == kRight ? "r" : "l";
}

// JSON value: fixed decimals, or null for an unknown (NaN) mean.
void append_value(std::string& out, double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, std::isfinite(v) ? "%.*f" : "null", decimals, v);
  out += buf;
}

std::string means_json(const StrideMeans& m) {
  struct Key {
    const char* name;
    double StrideMeans::*value;
    int decimals;
  };
  static constexpr Key kKeys[] = {{"stride_frequency_hz", &StrideMeans::stride_frequency_hz, 4},
                                  {"cadence_spm", &StrideMeans::cadence_spm, 2},
                                  {"stride_time_s", &StrideMeans::stride_time_s, 4},
                                  {"contact_time_s", &StrideMeans::contact_time_s, 4},
                                  {"flight_time_s", &StrideMeans::flight_time_s, 4},
                                  {"duty_factor", &StrideMeans::duty_factor, 4}};
  std::string out = "\"strides\": " + std::to_string(m.strides);
  for (const Key& key : kKeys) {
    out += std::string(", \"") + key.name + "\": ";
    append_value(out, m.*key.value, key.decimals);
  }
  return out + ", \"stride_length_m\": null, \"stride_angle_deg\": null";
}

}  // namespace

std::string_view gait_event_row(std::span<char> buffer, const GaitEvent& event, std::uint64_t frame,
                                double session_time_s) {
  LineBuilder line(buffer);
  line.text(side_name(event.side)).ch(',');
  line.text(event.type == GaitEventType::kFootStrike ? "foot_strike" : "toe_off").ch(',');
  line.u64(frame).ch(',').fixed(session_time_s, 6).ch('\n');
  return line.overflowed() ? std::string_view{} : line.view();
}

std::string_view stride_row(std::span<char> buffer, const Stride& s, double session_strike_s) {
  LineBuilder line(buffer);
  line.text(side_name(s.side)).ch(',').fixed(session_strike_s, 6);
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

std::string gait_summary_json(const StrideTotals& strides) {
  return means_json(strides.means(std::nullopt)) + ",\n \"per_side\": {\"r\": {" +
         means_json(strides.means(kRight)) + "},\n              \"l\": {" +
         means_json(strides.means(kLeft)) + "}}";
}

}  // namespace stridecam::device
