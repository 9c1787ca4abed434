#include "app/protocol/packet_codec.hpp"

#include <pb_decode.h>
#include <pb_encode.h>
#include <algorithm>
#include <bit>
#include <cstring>

namespace stridecam::protocol {
namespace {

// nanopb stores whatever integer the wire holds in a C enum field (proto3
// enums are open), and a C++ load of a value outside the enum's range is
// undefined. So enum fields are read through memcpy, and unknown values
// (a newer device's, or garbage) become the type's 0 = UNSPECIFIED before
// any other code looks at the packet.
template <typename Enum>
std::int32_t raw_enum(const Enum& field) {
  static_assert(sizeof(Enum) == sizeof(std::int32_t));
  std::int32_t value;
  std::memcpy(&value, &field, sizeof value);
  return value;
}

template <typename Enum>
void clear_unknown(Enum& field, std::int32_t max) {
  const std::int32_t value = raw_enum(field);
  if (value < 0 || value > max) {
    const std::int32_t unspecified = 0;
    std::memcpy(&field, &unspecified, sizeof unspecified);
  }
}

void clear_unknown_enums(stridecam_link_Packet& p) {
  switch (p.which_body) {
    case stridecam_link_Packet_session_start_tag: {
      auto& s = p.body.session_start;
      clear_unknown(s.angle_unit, _stridecam_link_AngleUnit_MAX);
      clear_unknown(s.angle_convention, _stridecam_link_AngleConvention_MAX);
      clear_unknown(s.frame_mode, _stridecam_link_FrameMode_MAX);
      clear_unknown(s.body_model.facing, _stridecam_link_Facing_MAX);
      return;
    }
    case stridecam_link_Packet_gait_event_tag:
      clear_unknown(p.body.gait_event.side, _stridecam_link_Side_MAX);
      clear_unknown(p.body.gait_event.kind, _stridecam_link_GaitEvent_Kind_MAX);
      return;
    case stridecam_link_Packet_stride_tag:
      clear_unknown(p.body.stride.side, _stridecam_link_Side_MAX);
      return;
    case stridecam_link_Packet_summary_tag:
      clear_unknown(p.body.summary.belt_speed_source, _stridecam_link_BeltSpeedSource_MAX);
      return;
    default:
      return;
  }
}

bool angles_in_range(const std::int32_t* cdeg, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (cdeg[i] <= -kMaxAbsAngleCdeg || cdeg[i] > kMaxAbsAngleCdeg) return false;
  }
  return true;
}

bool is_side(const stridecam_link_Side& side) {
  const std::int32_t v = raw_enum(side);
  return v == stridecam_link_Side_SIDE_RIGHT || v == stridecam_link_Side_SIDE_LEFT;
}

bool is_event_kind(const stridecam_link_GaitEvent_Kind& kind) {
  const std::int32_t v = raw_enum(kind);
  return v == stridecam_link_GaitEvent_Kind_KIND_FOOT_STRIKE ||
         v == stridecam_link_GaitEvent_Kind_KIND_TOE_OFF;
}

bool frame_is_well_formed(const stridecam_link_FrameAngles& frame) {
  const std::size_t expected = frame.valid ? kSegmentCount : 0;
  const bool fit_ok = frame.has_fit_percent ? frame.valid && frame.fit_percent <= kMaxFitPercent
                                            : true;  // absent: an older device
  return frame.segment_cdeg_count == expected && fit_ok &&
         angles_in_range(frame.segment_cdeg, frame.segment_cdeg_count);
}

bool fits_in_range(const std::uint8_t* percent, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (percent[i] > kMaxFitPercent) return false;
  }
  return true;
}

bool batch_is_well_formed(const stridecam_link_FrameBatch& batch) {
  if (batch.entry_count < 1 || batch.entry_count > kMaxBatchEntries) return false;
  if (batch.frame_step < 1) return false;
  if (batch.sensor_time_delta_us_count != batch.entry_count - 1) return false;
  if (batch.valid_mask >> batch.entry_count != 0) return false;
  const auto valid_entries = static_cast<std::size_t>(std::popcount(batch.valid_mask));
  // No fit at all (an older device) or one per valid entry.
  const bool fit_count_ok =
      batch.fit_percent_count == 0 || batch.fit_percent_count == valid_entries;
  return batch.segment_cdeg_count == valid_entries * kSegmentCount && fit_count_ok &&
         fits_in_range(batch.fit_percent, batch.fit_percent_count) &&
         angles_in_range(batch.segment_cdeg, batch.segment_cdeg_count);
}

bool session_start_is_well_formed(const stridecam_link_SessionStart& start) {
  return start.protocol_version == stridecam_link_ProtocolVersion_PROTOCOL_VERSION_CURRENT &&
         is_utf8(start.device_id) && is_utf8(start.firmware_version);
}

}  // namespace

bool is_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    std::uint32_t code = lead;
    if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      code = lead & 0x07U;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      code = lead & 0x0FU;
    } else if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
      code = lead & 0x1FU;
    } else if (lead >= 0x80) {
      return false;  // a continuation byte, or C0/C1/F5+ (overlong or out of range)
    }
    if (text.size() - i < length) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0U) != 0x80U) return false;
      code = (code << 6) | (next & 0x3FU);
    }
    const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
    const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
    if (overlong || surrogate || code > 0x10FFFF) return false;
    i += length;
  }
  return true;
}

bool set_wire_string(char (&field)[kMaxWireStringBytes + 1], std::string_view text) {
  field[0] = '\0';
  if (!is_utf8(text)) return false;
  std::size_t length = std::min(text.size(), kMaxWireStringBytes);
  while (length < text.size() && (static_cast<unsigned char>(text[length]) & 0xC0U) == 0x80U)
    --length;  // do not split a character
  std::memcpy(field, text.data(), length);
  field[length] = '\0';
  return length == text.size();
}

std::optional<std::size_t> encode_packet(const stridecam_link_Packet& packet,
                                         std::span<std::uint8_t> out) {
  pb_ostream_t stream = pb_ostream_from_buffer(out.data(), out.size());
  if (!pb_encode(&stream, stridecam_link_Packet_fields, &packet)) return std::nullopt;
  return stream.bytes_written;
}

std::size_t encoded_packet_size(const stridecam_link_Packet& packet) {
  std::size_t size = 0;
  if (!pb_get_encoded_size(&size, stridecam_link_Packet_fields, &packet)) return 0;
  return size;
}

bool decode_packet(std::span<const std::uint8_t> payload, stridecam_link_Packet& out) {
  out = stridecam_link_Packet_init_zero;
  pb_istream_t stream = pb_istream_from_buffer(payload.data(), payload.size());
  if (!pb_decode(&stream, stridecam_link_Packet_fields, &out)) return false;
  if (!is_well_formed(out)) return false;
  clear_unknown_enums(out);
  return true;
}

bool is_well_formed(const stridecam_link_Packet& packet) {
  switch (packet.which_body) {
    case stridecam_link_Packet_session_start_tag:
      return session_start_is_well_formed(packet.body.session_start);
    case stridecam_link_Packet_frame_tag:
      return frame_is_well_formed(packet.body.frame);
    case stridecam_link_Packet_frame_batch_tag:
      return batch_is_well_formed(packet.body.frame_batch);
    case stridecam_link_Packet_gait_event_tag:
      return is_side(packet.body.gait_event.side) && is_event_kind(packet.body.gait_event.kind);
    case stridecam_link_Packet_stride_tag:
      return is_side(packet.body.stride.side);
    case stridecam_link_Packet_summary_tag:
    case stridecam_link_Packet_status_tag:
      return true;
    default:
      return false;
  }
}

}  // namespace stridecam::protocol
