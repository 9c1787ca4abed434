#include "app/contract/session_summary_json.hpp"

#include <cmath>

#include "app/contract/summary_keys.hpp"

namespace stridecam::contract {
namespace {

std::string means_json(const StrideMeans& m) {
  struct Key {
    const JsonNumberKey& key;
    double StrideMeans::*value;
  };
  static constexpr Key kKeys[] = {{kStrideFrequencyKey, &StrideMeans::stride_frequency_hz},
                                  {kCadenceKey, &StrideMeans::cadence_spm},
                                  {kStrideTimeKey, &StrideMeans::stride_time_s},
                                  {kContactTimeKey, &StrideMeans::contact_time_s},
                                  {kFlightTimeKey, &StrideMeans::flight_time_s},
                                  {kDutyFactorKey, &StrideMeans::duty_factor}};
  std::string out = "\"strides\": " + std::to_string(m.strides);
  for (const Key& key : kKeys) {
    out += ", ";
    append_json_number(out, key.key, m.*key.value);
  }
  for (const JsonNumberKey& unknown : {kStrideLengthKey, kStrideAngleKey}) {
    out += ", ";
    append_json_number(out, unknown, NAN);
  }
  return out;
}

}  // namespace

std::string session_stride_summary_json(const StrideTotals& strides) {
  return means_json(strides.means(std::nullopt)) + ",\n \"per_side\": {\"r\": {" +
         means_json(strides.means(kRight)) + "},\n              \"l\": {" +
         means_json(strides.means(kLeft)) + "}}";
}

}  // namespace stridecam::contract
