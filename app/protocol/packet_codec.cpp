#include "app/protocol/packet_codec.hpp"

#include <pb_decode.h>
#include <pb_encode.h>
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
  return frame.segment_cdeg_count == expected &&
         angles_in_range(frame.segment_cdeg, frame.segment_cdeg_count);
}

bool batch_is_well_formed(const stridecam_link_FrameBatch& batch) {
  if (batch.entry_count < 1 || batch.entry_count > kMaxBatchEntries) return false;
  if (batch.frame_step < 1) return false;
  if (batch.sensor_time_delta_us_count != batch.entry_count - 1) return false;
  if (batch.valid_mask >> batch.entry_count != 0) return false;
  const auto valid_entries = static_cast<std::size_t>(std::popcount(batch.valid_mask));
  return batch.segment_cdeg_count == valid_entries * kSegmentCount &&
         angles_in_range(batch.segment_cdeg, batch.segment_cdeg_count);
}

}  // namespace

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
      return packet.body.session_start.protocol_version ==
             stridecam_link_ProtocolVersion_PROTOCOL_VERSION_CURRENT;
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
