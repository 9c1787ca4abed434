#include "app/protocol/packet_text.hpp"

#include <cinttypes>

#include "app/protocol/packet_codec.hpp"

namespace stridecam::protocol {
namespace {

const char* side_name(stridecam_link_Side v) {
  switch (v) {
    case stridecam_link_Side_SIDE_RIGHT:
      return "SIDE_RIGHT";
    case stridecam_link_Side_SIDE_LEFT:
      return "SIDE_LEFT";
    default:
      return "SIDE_UNSPECIFIED";
  }
}
const char* kind_name(stridecam_link_GaitEvent_Kind v) {
  switch (v) {
    case stridecam_link_GaitEvent_Kind_KIND_FOOT_STRIKE:
      return "KIND_FOOT_STRIKE";
    case stridecam_link_GaitEvent_Kind_KIND_TOE_OFF:
      return "KIND_TOE_OFF";
    default:
      return "KIND_UNSPECIFIED";
  }
}
const char* facing_name(stridecam_link_Facing v) {
  switch (v) {
    case stridecam_link_Facing_FACING_LEFT:
      return "FACING_LEFT";
    case stridecam_link_Facing_FACING_RIGHT:
      return "FACING_RIGHT";
    default:
      return "FACING_UNKNOWN";
  }
}
const char* mode_name(stridecam_link_FrameMode v) {
  switch (v) {
    case stridecam_link_FrameMode_FRAME_MODE_FULL_RATE:
      return "FRAME_MODE_FULL_RATE";
    case stridecam_link_FrameMode_FRAME_MODE_BATCHED:
      return "FRAME_MODE_BATCHED";
    case stridecam_link_FrameMode_FRAME_MODE_DECIMATED:
      return "FRAME_MODE_DECIMATED";
    default:
      return "FRAME_MODE_UNSPECIFIED";
  }
}
const char* unit_name(stridecam_link_AngleUnit v) {
  return v == stridecam_link_AngleUnit_ANGLE_UNIT_CENTIDEGREE ? "ANGLE_UNIT_CENTIDEGREE"
                                                              : "ANGLE_UNIT_UNSPECIFIED";
}
const char* convention_name(stridecam_link_AngleConvention v) {
  return v == stridecam_link_AngleConvention_ANGLE_CONVENTION_SAGITTAL_RUNNER_FRAME_V1
             ? "ANGLE_CONVENTION_SAGITTAL_RUNNER_FRAME_V1"
             : "ANGLE_CONVENTION_UNSPECIFIED";
}
const char* belt_name(stridecam_link_BeltSpeedSource v) {
  switch (v) {
    case stridecam_link_BeltSpeedSource_BELT_SPEED_SOURCE_GIVEN:
      return "BELT_SPEED_SOURCE_GIVEN";
    case stridecam_link_BeltSpeedSource_BELT_SPEED_SOURCE_ESTIMATED:
      return "BELT_SPEED_SOURCE_ESTIMATED";
    default:
      return "BELT_SPEED_SOURCE_UNSPECIFIED";
  }
}

// RFC 8259 escaping; the text is UTF-8 (decode_packet checks it), so every
// other byte passes through.
void json_string(TextSink& out, const char* text) {
  out.append("\"");
  for (const char* c = text; *c != '\0'; ++c) {
    const auto byte = static_cast<unsigned char>(*c);
    switch (byte) {
      case '"':
      case '\\':
        out.append("\\%c", *c);
        break;
      case '\n':
        out.append("\\n");
        break;
      case '\r':
        out.append("\\r");
        break;
      case '\t':
        out.append("\\t");
        break;
      default:
        if (byte < 0x20)
          out.append("\\u%04x", byte);
        else
          out.append("%c", *c);
    }
  }
  out.append("\"");
}

template <typename T>
void json_array(TextSink& out, const T* values, pb_size_t count) {
  out.append("[");
  for (pb_size_t i = 0; i < count; ++i) {
    out.append(i == 0 ? "%" PRId64 : ",%" PRId64, static_cast<std::int64_t>(values[i]));
  }
  out.append("]");
}

void json_status(const stridecam_link_LinkStatus& s, TextSink& out) {
  out.append("{\"frames_captured\":%" PRIu32 ",\"frames_sent\":%" PRIu32
             ",\"frames_decimated\":%" PRIu32 ",\"frames_dropped\":%" PRIu32
             ",\"frames_pending\":%" PRIu32 ",\"link_overruns\":%" PRIu32
             ",\"link_disconnects\":%" PRIu32 ",\"bytes_sent\":%" PRIu64
             ",\"link_bytes_per_s\":%" PRIu32 ",\"pipeline_frames_dropped\":%" PRIu32
             ",\"error_count\":%" PRIu32 ",\"last_error_code\":%" PRIu32,
             s.frames_captured, s.frames_sent, s.frames_decimated, s.frames_dropped,
             s.frames_pending, s.link_overruns, s.link_disconnects, s.bytes_sent,
             s.link_bytes_per_s, s.pipeline_frames_dropped, s.error_count, s.last_error_code);
  if (s.has_soc_temperature_cdeg)
    out.append(",\"soc_temperature_cdeg\":%" PRId32, s.soc_temperature_cdeg);
  out.append(",\"uptime_us\":%" PRIu64 ",\"control_packets_dropped\":%" PRIu32 "}", s.uptime_us,
             s.control_packets_dropped);
}

void json_side(const stridecam_link_SideSummary& s, TextSink& out) {
  out.append("{\"strides\":%" PRIu32 ",\"stride_frequency_mhz\":%" PRIu32
             ",\"cadence_centi_spm\":%" PRIu32 ",\"stride_length_mm\":%" PRIu32
             ",\"contact_time_us\":%" PRIu32 ",\"flight_time_us\":%" PRIu32
             ",\"duty_factor_permille\":%" PRIu32 ",\"stride_angle_cdeg\":%" PRId32 "}",
             s.strides, s.stride_frequency_mhz, s.cadence_centi_spm, s.stride_length_mm,
             s.contact_time_us, s.flight_time_us, s.duty_factor_permille, s.stride_angle_cdeg);
}

void json_session_start(const stridecam_link_SessionStart& s, TextSink& out) {
  out.append("{\"protocol_version\":%" PRIu32 ",\"device_id\":", s.protocol_version);
  json_string(out, s.device_id);
  out.append(",\"firmware_version\":");
  json_string(out, s.firmware_version);
  out.append(",\"fps_milli\":%" PRIu32 ",\"processing_width_px\":%" PRIu32
             ",\"processing_height_px\":%" PRIu32
             ",\"angle_unit\":\"%s\",\"angle_convention\":\"%s\"",
             s.fps_milli, s.processing_width_px, s.processing_height_px, unit_name(s.angle_unit),
             convention_name(s.angle_convention));
  if (s.has_body_model) {
    out.append(",\"body_model\":{\"segment_count\":%" PRIu32 ",\"subject_height_mm\":%" PRIu32
               ",\"segment_length_mm\":",
               s.body_model.segment_count, s.body_model.subject_height_mm);
    json_array(out, s.body_model.segment_length_mm, s.body_model.segment_length_mm_count);
    out.append(",\"facing\":\"%s\"}", facing_name(s.body_model.facing));
  }
  out.append(
      ",\"session_id\":%" PRIu32 ",\"link_baud\":%" PRIu32
      ",\"frame_mode\":\"%s\",\"frame_decimation\":%" PRIu32 ",\"frames_per_batch\":%" PRIu32 "}",
      s.session_id, s.link_baud, mode_name(s.frame_mode), s.frame_decimation, s.frames_per_batch);
}

void json_frame(const stridecam_link_FrameAngles& f, TextSink& out) {
  out.append("{\"frame\":%" PRIu32 ",\"sensor_time_us\":%" PRIu64 ",\"valid\":%s,\"segment_cdeg\":",
             f.frame, f.sensor_time_us, f.valid ? "true" : "false");
  json_array(out, f.segment_cdeg, f.segment_cdeg_count);
  if (f.has_fit_percent) out.append(",\"fit_percent\":%u", static_cast<unsigned>(f.fit_percent));
  out.append("}");
}

void json_frame_batch(const stridecam_link_FrameBatch& b, TextSink& out) {
  out.append("{\"first_frame\":%" PRIu32 ",\"frame_step\":%" PRIu32
             ",\"first_sensor_time_us\":%" PRIu64 ",\"sensor_time_delta_us\":",
             b.first_frame, b.frame_step, b.first_sensor_time_us);
  json_array(out, b.sensor_time_delta_us, b.sensor_time_delta_us_count);
  out.append(",\"valid_mask\":%" PRIu32 ",\"segment_cdeg\":", b.valid_mask);
  json_array(out, b.segment_cdeg, b.segment_cdeg_count);
  out.append(",\"entry_count\":%" PRIu32 ",\"fit_percent\":", b.entry_count);
  json_array(out, b.fit_percent, b.fit_percent_count);
  out.append("}");
}

void json_stride(const stridecam_link_StrideParameters& s, TextSink& out) {
  out.append("{\"stride_index\":%" PRIu32 ",\"side\":\"%s\",\"start_time_us\":%" PRIu64
             ",\"duration_us\":%" PRIu32 ",\"contact_time_us\":%" PRIu32
             ",\"flight_time_us\":%" PRIu32 ",\"cadence_centi_spm\":%" PRIu32
             ",\"stride_length_mm\":%" PRIu32 ",\"duty_factor_permille\":%" PRIu32
             ",\"stride_angle_cdeg\":%" PRId32 "}",
             s.stride_index, side_name(s.side), s.start_time_us, s.duration_us, s.contact_time_us,
             s.flight_time_us, s.cadence_centi_spm, s.stride_length_mm, s.duty_factor_permille,
             s.stride_angle_cdeg);
}

void json_summary(const stridecam_link_SessionSummary& m, TextSink& out) {
  out.append("{\"frames\":%" PRIu32 ",\"valid_frames\":%" PRIu32, m.frames, m.valid_frames);
  const struct {
    bool has;
    const char* name;
    const stridecam_link_SideSummary& side;
  } sides[] = {
      {m.has_both, "both", m.both}, {m.has_right, "right", m.right}, {m.has_left, "left", m.left}};
  for (const auto& side : sides) {
    if (!side.has) continue;
    out.append(",\"%s\":", side.name);
    json_side(side.side, out);
  }
  out.append(",\"belt_speed_mmps\":%" PRIu32 ",\"belt_speed_source\":\"%s\"", m.belt_speed_mmps,
             belt_name(m.belt_speed_source));
  if (m.has_link) {
    out.append(",\"link\":");
    json_status(m.link, out);
  }
  out.append("}");
}

void json_body(const stridecam_link_Packet& p, TextSink& out) {
  switch (p.which_body) {
    case stridecam_link_Packet_session_start_tag:
      json_session_start(p.body.session_start, out);
      return;
    case stridecam_link_Packet_frame_tag:
      json_frame(p.body.frame, out);
      return;
    case stridecam_link_Packet_frame_batch_tag:
      json_frame_batch(p.body.frame_batch, out);
      return;
    case stridecam_link_Packet_gait_event_tag: {
      const auto& e = p.body.gait_event;
      out.append("{\"side\":\"%s\",\"kind\":\"%s\",\"frame\":%" PRIu32 ",\"time_us\":%" PRIu64 "}",
                 side_name(e.side), kind_name(e.kind), e.frame, e.time_us);
      return;
    }
    case stridecam_link_Packet_stride_tag:
      json_stride(p.body.stride, out);
      return;
    case stridecam_link_Packet_summary_tag:
      json_summary(p.body.summary, out);
      return;
    case stridecam_link_Packet_status_tag:
      json_status(p.body.status, out);
      return;
    default:
      out.append("{}");
  }
}

int type_index(const stridecam_link_Packet& p) {
  return static_cast<int>(p.which_body) & 7;
}

// `fit_percent` null: no fit (an invalid frame, or an older device's).
void csv_frame_row(std::uint32_t frame, std::uint64_t time_us, bool valid, const std::int32_t* cdeg,
                   const std::uint8_t* fit_percent, TextSink& out) {
  out.append("frame,%" PRIu32 ",%.6f,%d", frame, static_cast<double>(time_us) / 1e6, valid ? 1 : 0);
  for (std::size_t i = 0; i < kSegmentCount; ++i) {
    if (valid)
      out.append(",%.2f", cdeg[i] / 100.0);
    else
      out.append(",");
  }
  if (valid && fit_percent != nullptr)
    out.append(",%.2f\n", static_cast<double>(*fit_percent) / 100.0);
  else
    out.append(",\n");
}

constexpr const char* kFrameHeader =
    "#frame,frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,fit";
constexpr const char* kSessionStartHeader =
    "#session_start,protocol_version,device_id,firmware_version,fps,width_px,height_px,link_baud,"
    "frame_mode,frame_decimation,frames_per_batch";
constexpr const char* kGaitEventHeader = "#gait_event,side,event,frame,time_s";
constexpr const char* kStrideHeader =
    "#stride,stride_index,side,start_time_s,duration_s,contact_time_s,flight_time_s,cadence_spm,"
    "stride_length_m,duty_factor,stride_angle_deg";
constexpr const char* kStatusHeader =
    "#status,uptime_s,frames_captured,frames_sent,frames_decimated,frames_dropped,frames_pending,"
    "link_overruns,link_disconnects,bytes_sent,link_bytes_per_s,errors,soc_temperature_c";
constexpr const char* kSummaryHeader =
    "#summary,uptime_s,frames_captured,frames_sent,frames_decimated,frames_dropped,frames_pending,"
    "link_overruns,link_disconnects,bytes_sent,link_bytes_per_s,errors,soc_temperature_c";

void csv_session_start(const stridecam_link_SessionStart& s, TextSink& out) {
  out.append("session_start,%" PRIu32 ",%s,%s,%.3f,%" PRIu32 ",%" PRIu32 ",%" PRIu32 ",%s,%" PRIu32
             ",%" PRIu32 "\n",
             s.protocol_version, CsvField(s.device_id).c_str(),
             CsvField(s.firmware_version).c_str(), s.fps_milli / 1000.0, s.processing_width_px,
             s.processing_height_px, s.link_baud, mode_name(s.frame_mode), s.frame_decimation,
             s.frames_per_batch);
}

void csv_frame_batch(const stridecam_link_FrameBatch& b, TextSink& out) {
  std::uint64_t time_us = b.first_sensor_time_us;
  pb_size_t angle_index = 0;
  for (std::uint32_t i = 0; i < b.entry_count; ++i) {
    if (i > 0) time_us += b.sensor_time_delta_us[i - 1];
    const bool valid = (b.valid_mask >> i) & 1U;
    const pb_size_t valid_index = angle_index / kSegmentCount;
    csv_frame_row(
        b.first_frame + i * b.frame_step, time_us, valid,
        valid ? &b.segment_cdeg[angle_index] : nullptr,
        valid && valid_index < b.fit_percent_count ? &b.fit_percent[valid_index] : nullptr, out);
    if (valid) angle_index += kSegmentCount;
  }
}

void csv_gait_event(const stridecam_link_GaitEvent& e, TextSink& out) {
  out.append("gait_event,%s,%s,%" PRIu32 ",%.6f\n",
             e.side == stridecam_link_Side_SIDE_RIGHT ? "r" : "l",
             e.kind == stridecam_link_GaitEvent_Kind_KIND_FOOT_STRIKE ? "foot_strike" : "toe_off",
             e.frame, static_cast<double>(e.time_us) / 1e6);
}

void csv_stride(const stridecam_link_StrideParameters& s, TextSink& out) {
  out.append("stride,%" PRIu32 ",%s,%.6f,%.6f,%.6f,%.6f,%.2f,%.3f,%.3f,%.2f\n", s.stride_index,
             s.side == stridecam_link_Side_SIDE_RIGHT ? "r" : "l",
             static_cast<double>(s.start_time_us) / 1e6, s.duration_us / 1e6,
             s.contact_time_us / 1e6, s.flight_time_us / 1e6, s.cadence_centi_spm / 100.0,
             s.stride_length_mm / 1000.0, s.duty_factor_permille / 1000.0,
             s.stride_angle_cdeg / 100.0);
}

// A status packet's counters, or a summary's (the same fields).
void csv_link_counters(const char* row, const stridecam_link_LinkStatus& s, TextSink& out) {
  out.append("%s,%.3f,%" PRIu32 ",%" PRIu32 ",%" PRIu32 ",%" PRIu32 ",%" PRIu32 ",%" PRIu32
             ",%" PRIu32 ",%" PRIu64 ",%" PRIu32 ",%" PRIu32 ",",
             row, static_cast<double>(s.uptime_us) / 1e6, s.frames_captured, s.frames_sent,
             s.frames_decimated, s.frames_dropped, s.frames_pending, s.link_overruns,
             s.link_disconnects, s.bytes_sent, s.link_bytes_per_s, s.error_count);
  if (s.has_soc_temperature_cdeg) out.append("%.2f", s.soc_temperature_cdeg / 100.0);
  out.append("\n");
}

}  // namespace

const char* packet_type_name(const stridecam_link_Packet& packet) {
  switch (packet.which_body) {
    case stridecam_link_Packet_session_start_tag:
      return "session_start";
    case stridecam_link_Packet_frame_tag:
      return "frame";
    case stridecam_link_Packet_frame_batch_tag:
      return "frame_batch";
    case stridecam_link_Packet_gait_event_tag:
      return "gait_event";
    case stridecam_link_Packet_stride_tag:
      return "stride";
    case stridecam_link_Packet_summary_tag:
      return "summary";
    case stridecam_link_Packet_status_tag:
      return "status";
    default:
      return "unknown";
  }
}

void append_packet_json(const stridecam_link_Packet& packet, TextSink& out) {
  out.append("{\"%s\":", packet_type_name(packet));
  json_body(packet, out);
  out.append("}");
}

CsvField::CsvField(const char* text) {
  bool quote = false;
  for (const char* c = text; *c != '\0'; ++c)
    quote = quote || *c == ',' || *c == '"' || *c == '\n' || *c == '\r';
  std::size_t length = 0;
  const auto put = [&](char c) {
    if (length + 1 < sizeof field_) field_[length++] = c;
  };
  if (quote) put('"');
  for (const char* c = text; *c != '\0'; ++c) {
    if (*c == '"') put('"');  // a quote inside is doubled
    put(*c);
  }
  if (quote) put('"');
  field_[length] = '\0';
}

void CsvPacketWriter::header_once(int index, const char* header, TextSink& out) {
  if (header_written_[index]) return;
  header_written_[index] = true;
  out.append("%s\n", header);
}

void CsvPacketWriter::append(const stridecam_link_Packet& p, TextSink& out) {
  switch (p.which_body) {
    case stridecam_link_Packet_session_start_tag:
      header_once(type_index(p), kSessionStartHeader, out);
      csv_session_start(p.body.session_start, out);
      return;
    case stridecam_link_Packet_frame_tag: {
      header_once(stridecam_link_Packet_frame_tag, kFrameHeader, out);
      const auto& f = p.body.frame;
      csv_frame_row(f.frame, f.sensor_time_us, f.valid, f.segment_cdeg,
                    f.has_fit_percent ? &f.fit_percent : nullptr, out);
      return;
    }
    case stridecam_link_Packet_frame_batch_tag:
      header_once(stridecam_link_Packet_frame_tag, kFrameHeader, out);
      csv_frame_batch(p.body.frame_batch, out);
      return;
    case stridecam_link_Packet_gait_event_tag:
      header_once(type_index(p), kGaitEventHeader, out);
      csv_gait_event(p.body.gait_event, out);
      return;
    case stridecam_link_Packet_stride_tag:
      header_once(type_index(p), kStrideHeader, out);
      csv_stride(p.body.stride, out);
      return;
    case stridecam_link_Packet_status_tag:
      header_once(type_index(p), kStatusHeader, out);
      csv_link_counters("status", p.body.status, out);
      return;
    case stridecam_link_Packet_summary_tag:
      header_once(type_index(p), kSummaryHeader, out);
      csv_link_counters("summary", p.body.summary.link, out);
      return;
    default:
      return;
  }
}

}  // namespace stridecam::protocol
