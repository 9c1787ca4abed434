#include "app/analyze/summary_json.hpp"

#include <cmath>
#include <cstdio>

namespace stridecam {
namespace {

void number(std::string& out, const char* key, double v, int decimals) {
  char buf[96];
  if (std::isfinite(v))
    std::snprintf(buf, sizeof buf, "\"%s\": %.*f", key, decimals, v);
  else
    std::snprintf(buf, sizeof buf, "\"%s\": null", key);
  out += buf;
}

void stat(std::string& out, const char* key, const Stat& s, int decimals, const char* indent) {
  number(out, key, s.mean, decimals);
  out += ",\n";
  out += indent;
  const std::string sd = std::string(key) + "_sd";
  number(out, sd.c_str(), s.n > 0 ? s.sd : NAN, decimals);
}

void parameters(std::string& out, const GaitParameters& p, const char* indent) {
  out += indent;
  out += "\"strides\": " + std::to_string(p.strides) + ",\n" + indent;
  if (p.steps > 0) out += "\"steps\": " + std::to_string(p.steps) + ",\n" + indent;
  stat(out, "stride_frequency_hz", p.stride_frequency_hz, 4, indent);
  out += ",\n" + std::string(indent);
  stat(out, "cadence_spm", p.cadence_spm, 2, indent);
  out += ",\n" + std::string(indent);
  stat(out, "stride_time_s", p.stride_time_s, 4, indent);
  out += ",\n" + std::string(indent);
  stat(out, "stride_length_m", p.stride_length_m, 4, indent);
  out += ",\n" + std::string(indent);
  stat(out, "step_length_m", p.step_length_m, 4, indent);
  out += ",\n" + std::string(indent);
  stat(out, "contact_time_s", p.contact_time_s, 4, indent);
  out += ",\n" + std::string(indent);
  stat(out, "flight_time_s", p.flight_time_s, 4, indent);
  out += ",\n" + std::string(indent);
  stat(out, "duty_factor", p.duty_factor, 4, indent);
  out += ",\n" + std::string(indent);
  stat(out, "stride_angle_deg", p.stride_angle_deg, 3, indent);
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
  number(out, "fps", a.fps, 3);
  out += ",\n  \"frames\": " + std::to_string(a.frames);
  out += ",\n  \"valid_frames\": " + std::to_string(a.valid_frames) + ",\n";
  parameters(out, a.all, "  ");
  out += ",\n  ";
  number(out, "belt_speed_mps", a.belt_speed_mps, 4);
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
  number(out, "px_per_m", a.px_per_m, 3);
  out += ",\n  ";
  number(out, "belt_line_y_px", a.belt_line_y_px, 2);
  out += ",\n  \"per_side\": {\n    \"r\": {\n";
  parameters(out, a.side[kRight], "      ");
  out += "\n    },\n    \"l\": {\n";
  parameters(out, a.side[kLeft], "      ");
  out += "\n    }\n  },\n  \"per_stride\": [";
  for (std::size_t i = 0; i < a.strides.size(); ++i) {
    const Stride& st = a.strides[i];
    out += i ? ",\n    {" : "\n    {";
    out += st.side == kRight ? "\"side\": \"r\", " : "\"side\": \"l\", ";
    number(out, "foot_strike_s", st.strike_s, 4);
    out += ", ";
    number(out, "stride_time_s", st.stride_time_s, 4);
    out += ", ";
    number(out, "contact_time_s", st.contact_time_s, 4);
    out += ", ";
    number(out, "flight_time_s", st.flight_time_s, 4);
    out += ", ";
    number(out, "step_time_s", st.step_time_s, 4);
    out += ", ";
    number(out, "stride_length_m", st.stride_length_m, 4);
    out += ", ";
    number(out, "step_length_m", st.step_length_m, 4);
    out += ", ";
    number(out, "stride_angle_deg", st.stride_angle_deg, 3);
    out += "}";
  }
  out += a.strides.empty() ? "],\n  \"notes\": [" : "\n  ],\n  \"notes\": [";
  for (std::size_t i = 0; i < a.notes.size(); ++i)
    out += (i ? ", \"" : "\"") + escaped(a.notes[i]) + "\"";
  out += "]\n}\n";
  return out;
}

}  // namespace stridecam
