#include "app/contract/summary_json.hpp"

#include <cmath>
#include <iterator>
#include <utility>

#include "app/contract/summary_keys.hpp"

namespace stridecam::contract {
namespace {

// The mean under the key's name, its SD under `<name>_sd`.
void stat(std::string& out, const JsonNumberKey& key, const Stat& s, const char* indent) {
  append_json_number(out, key, s.mean);
  out += ",\n";
  out += indent;
  const std::string sd = std::string(key.name) + "_sd";
  append_json_number(out, {sd, key.decimals}, s.n > 0 ? s.sd : NAN);
}

void parameters(std::string& out, const GaitParameters& p, const char* indent) {
  out += indent;
  out += "\"strides\": " + std::to_string(p.strides) + ",\n" + indent;
  if (p.steps > 0) out += "\"steps\": " + std::to_string(p.steps) + ",\n" + indent;
  struct Entry {
    const JsonNumberKey& key;
    Stat GaitParameters::*stat;
  };
  static constexpr Entry kEntries[] = {{kStrideFrequencyKey, &GaitParameters::stride_frequency_hz},
                                       {kCadenceKey, &GaitParameters::cadence_spm},
                                       {kStrideTimeKey, &GaitParameters::stride_time_s},
                                       {kStrideLengthKey, &GaitParameters::stride_length_m},
                                       {kStepLengthKey, &GaitParameters::step_length_m},
                                       {kContactTimeKey, &GaitParameters::contact_time_s},
                                       {kFlightTimeKey, &GaitParameters::flight_time_s},
                                       {kDutyFactorKey, &GaitParameters::duty_factor},
                                       {kStrideAngleKey, &GaitParameters::stride_angle_deg}};
  for (const Entry& e : kEntries) {
    if (&e != kEntries) out += ",\n" + std::string(indent);
    stat(out, e.key, p.*e.stat, indent);
  }
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string format_summary_json(const GaitAnalysis& a) {
  std::string out = "{\n  ";
  append_json_number(out, kFpsKey, a.fps);
  out += ",\n  \"frames\": " + std::to_string(a.frames);
  out += ",\n  \"valid_frames\": " + std::to_string(a.valid_frames) + ",\n";
  parameters(out, a.all, "  ");
  out += ",\n  ";
  append_json_number(out, {"belt_speed_mps", 4}, a.belt_speed_mps);
  out += ",\n  \"belt_speed_source\": ";
  out += a.belt_speed_source == BeltSpeedSource::kGiven       ? "\"given\""
         : a.belt_speed_source == BeltSpeedSource::kEstimated ? "\"estimated\""
                                                              : "null";
  out += ",\n  \"treadmill\": ";
  out += a.treadmill ? "true" : "false";
  out += ",\n  \"metric_scale_source\": ";
  out += a.scale_source == ScaleSource::kCalibration     ? "\"calibration\""
         : a.scale_source == ScaleSource::kSubjectHeight ? "\"subject_height\""
                                                         : "null";
  out += ",\n  ";
  append_json_number(out, {"px_per_m", 3}, a.px_per_m);
  out += ",\n  ";
  append_json_number(out, {"belt_line_y_px", 2}, a.belt_line_y_px);
  out += ",\n  ";
  append_json_number(out, {"belt_roll_deg", 2}, belt_roll_deg(a));
  out += ",\n  \"per_side\": {\n    \"r\": {\n";
  parameters(out, a.side[kRight], "      ");
  out += "\n    },\n    \"l\": {\n";
  parameters(out, a.side[kLeft], "      ");
  out += "\n    }\n  },\n  \"per_stride\": [";
  for (std::size_t i = 0; i < a.strides.size(); ++i) {
    const Stride& st = a.strides[i];
    out += i ? ",\n    {" : "\n    {";
    out += st.side == kRight ? "\"side\": \"r\", " : "\"side\": \"l\", ";
    const std::pair<const JsonNumberKey&, double> fields[] = {
        {kFootStrikeKey, st.strike_s},        {kStrideTimeKey, st.stride_time_s},
        {kContactTimeKey, st.contact_time_s}, {kFlightTimeKey, st.flight_time_s},
        {kStepTimeKey, st.step_time_s},       {kStrideLengthKey, st.stride_length_m},
        {kStepLengthKey, st.step_length_m},   {kStrideAngleKey, st.stride_angle_deg}};
    for (std::size_t f = 0; f < std::size(fields); ++f) {
      if (f > 0) out += ", ";
      append_json_number(out, fields[f].first, fields[f].second);
    }
    out += "}";
  }
  out += a.strides.empty() ? "],\n  \"notes\": [" : "\n  ],\n  \"notes\": [";
  for (std::size_t i = 0; i < a.notes.size(); ++i)
    out += (i ? ", \"" : "\"") + escaped(a.notes[i]) + "\"";
  out += "]\n}\n";
  return out;
}

}  // namespace stridecam::contract
