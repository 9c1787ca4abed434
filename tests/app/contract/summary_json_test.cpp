// The summary's number keys: one spelling and precision for analyze and the
// device, null for an unknown value.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/contract/session_summary_json.hpp"
#include "app/contract/summary_keys.hpp"

namespace stridecam::contract {
namespace {

TEST(SummaryKeys, NumbersCarryTheirKeysDecimalsAndUnknownIsNull) {
  std::string out;
  append_json_number(out, kCadenceKey, 171.996);
  out += ", ";
  append_json_number(out, kStrideAngleKey, -1.23456);
  out += ", ";
  append_json_number(out, kDutyFactorKey, NAN);
  EXPECT_EQ(out, "\"cadence_spm\": 172.00, \"stride_angle_deg\": -1.235, \"duty_factor\": null");
}

TEST(SessionSummary, StrideKeysForBothSidesAndEach) {
  Stride s;
  s.side = kRight;
  s.strike_s = 1.0;
  s.stride_time_s = 0.8;
  s.contact_time_s = 0.2;
  s.flight_time_s = 0.2;
  s.step_time_s = 0.4;
  s.next_strike_s = 1.8;
  StrideTotals totals;
  totals.add(s);
  const std::string right =
      "\"strides\": 1, \"stride_frequency_hz\": 1.2500, \"cadence_spm\": 150.00, "
      "\"stride_time_s\": 0.8000, \"contact_time_s\": 0.2000, \"flight_time_s\": 0.2000, "
      "\"duty_factor\": 0.2500, \"stride_length_m\": null, \"stride_angle_deg\": null";
  const std::string left =
      "\"strides\": 0, \"stride_frequency_hz\": null, \"cadence_spm\": null, "
      "\"stride_time_s\": null, \"contact_time_s\": null, \"flight_time_s\": null, "
      "\"duty_factor\": null, \"stride_length_m\": null, \"stride_angle_deg\": null";
  EXPECT_EQ(session_stride_summary_json(totals), right + ",\n \"per_side\": {\"r\": {" + right +
                                                     "},\n              \"l\": {" + left + "}}");
}

}  // namespace
}  // namespace stridecam::contract
