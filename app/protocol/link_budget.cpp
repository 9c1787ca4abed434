#include "app/protocol/link_budget.hpp"

#include <array>
#include <cmath>

#include "app/protocol/link_frame.hpp"
#include "app/protocol/packet_codec.hpp"

namespace stridecam::protocol {
namespace {

constexpr std::uint32_t kWorstFrameNumber = (1U << 21) - 1;  // 4.8 h at 120 fps
constexpr std::uint64_t kWorstTimeUs = (1ULL << 35) - 1;     // 9.5 h
constexpr std::int32_t kWorstAngleCdeg = kMaxAbsAngleCdeg - 1;
constexpr std::uint32_t kWorstSequence = (1U << 28) - 1;  // 23 days at 133 packets/s

std::uint32_t wire_bytes(const stridecam_link_Packet& packet) {
  std::array<std::uint8_t, kMaxPayloadBytes> payload;
  std::array<std::uint8_t, kMaxWireFrameBytes> wire;
  const auto payload_length = encode_packet(packet, payload);
  if (!payload_length) return kMaxWireFrameBytes;
  const auto wire_length =
      write_link_frame(kWorstSequence, std::span(payload.data(), *payload_length), wire);
  return wire_length ? static_cast<std::uint32_t>(*wire_length) : kMaxWireFrameBytes;
}

}  // namespace

std::uint32_t worst_frame_angles_wire_bytes() {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_frame_tag;
  stridecam_link_FrameAngles& f = packet.body.frame;
  f.frame = kWorstFrameNumber;
  f.sensor_time_us = kWorstTimeUs;
  f.valid = true;
  f.segment_cdeg_count = kSegmentCount;
  for (std::int32_t& a : f.segment_cdeg)
    a = -kWorstAngleCdeg;
  f.has_fit_percent = true;
  f.fit_percent = kMaxFitPercent;
  return wire_bytes(packet);
}

std::uint32_t worst_frame_batch_wire_bytes(std::uint32_t entries, std::uint32_t frame_step,
                                           double fps) {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_frame_batch_tag;
  stridecam_link_FrameBatch& b = packet.body.frame_batch;
  b.first_frame = kWorstFrameNumber;
  b.frame_step = frame_step;
  b.first_sensor_time_us = kWorstTimeUs;
  b.entry_count = entries;
  b.valid_mask = (1U << entries) - 1U;
  // Sensor timestamps jitter; allow 1.5 frame periods per step.
  const auto delta_us = static_cast<std::uint32_t>(1.5e6 * frame_step / fps);
  b.sensor_time_delta_us_count = static_cast<pb_size_t>(entries - 1);
  for (std::uint32_t i = 0; i + 1 < entries; ++i)
    b.sensor_time_delta_us[i] = delta_us;
  b.segment_cdeg_count = static_cast<pb_size_t>(entries * kSegmentCount);
  for (pb_size_t i = 0; i < b.segment_cdeg_count; ++i)
    b.segment_cdeg[i] = -kWorstAngleCdeg;
  b.fit_percent_count = static_cast<pb_size_t>(entries);
  for (pb_size_t i = 0; i < b.fit_percent_count; ++i)
    b.fit_percent[i] = kMaxFitPercent;
  return wire_bytes(packet);
}

std::uint32_t worst_gait_event_wire_bytes() {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_gait_event_tag;
  packet.body.gait_event = {stridecam_link_Side_SIDE_LEFT,
                            stridecam_link_GaitEvent_Kind_KIND_TOE_OFF, kWorstFrameNumber,
                            kWorstTimeUs};
  return wire_bytes(packet);
}

std::uint32_t worst_stride_wire_bytes() {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_stride_tag;
  stridecam_link_StrideParameters& s = packet.body.stride;
  s.stride_index = 1U << 20;
  s.side = stridecam_link_Side_SIDE_LEFT;
  s.start_time_us = kWorstTimeUs;
  s.duration_us = 2'000'000;
  s.contact_time_us = 1'000'000;
  s.flight_time_us = 1'000'000;
  s.cadence_centi_spm = 30000;
  s.stride_length_mm = 9000;
  s.duty_factor_permille = 1000;
  s.stride_angle_cdeg = -kWorstAngleCdeg;
  return wire_bytes(packet);
}

std::uint32_t worst_status_wire_bytes() {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_status_tag;
  stridecam_link_LinkStatus& s = packet.body.status;
  s.frames_captured = s.frames_sent = s.frames_decimated = s.frames_dropped = kWorstFrameNumber;
  s.frames_pending = 64;
  s.link_overruns = s.link_disconnects = s.error_count = s.control_packets_dropped = 1U << 20;
  s.pipeline_frames_dropped = kWorstFrameNumber;
  s.bytes_sent = 1ULL << 35;
  s.link_bytes_per_s = 92160;
  s.last_error_code = 255;
  s.has_soc_temperature_cdeg = true;
  s.soc_temperature_cdeg = 12000;
  s.uptime_us = kWorstTimeUs;
  return wire_bytes(packet);
}

LinkPlan plan_link(const LinkBudgetConfig& config) {
  LinkPlan plan;
  plan.capacity_bytes_per_s = config.baud / 10U;
  plan.budget_bytes_per_s =
      static_cast<std::uint32_t>(std::floor(plan.capacity_bytes_per_s * config.budget_fraction));
  plan.control_reserve_bytes_per_s = static_cast<std::uint32_t>(std::ceil(
      config.max_steps_per_s * (2.0 * worst_gait_event_wire_bytes() + worst_stride_wire_bytes()) +
      config.status_per_s * worst_status_wire_bytes()));
  const double frame_budget =
      static_cast<double>(plan.budget_bytes_per_s) - plan.control_reserve_bytes_per_s;
  const double fps = config.fps > 0.0 ? config.fps : 1.0;

  const double full_rate = fps * worst_frame_angles_wire_bytes();
  if (full_rate <= frame_budget) {
    plan.frame_bytes_per_s = static_cast<std::uint32_t>(std::ceil(full_rate));
    return plan;
  }
  for (std::uint32_t entries = 2; entries <= kMaxBatchEntries; ++entries) {
    const double rate = fps / entries * worst_frame_batch_wire_bytes(entries, 1, fps);
    if (rate <= frame_budget) {
      plan.mode = stridecam_link_FrameMode_FRAME_MODE_BATCHED;
      plan.frames_per_batch = entries;
      plan.frame_bytes_per_s = static_cast<std::uint32_t>(std::ceil(rate));
      return plan;
    }
  }
  plan.mode = stridecam_link_FrameMode_FRAME_MODE_DECIMATED;
  plan.frames_per_batch = kMaxBatchEntries;
  const auto max_decimation = static_cast<std::uint32_t>(std::ceil(fps));  // >= 1 frame/s
  for (std::uint32_t step = 2; step <= max_decimation; ++step) {
    const double rate =
        fps / step / kMaxBatchEntries * worst_frame_batch_wire_bytes(kMaxBatchEntries, step, fps);
    plan.decimation = step;
    plan.frame_bytes_per_s = static_cast<std::uint32_t>(std::ceil(rate));
    if (rate <= frame_budget) return plan;
  }
  plan.fits = false;
  return plan;
}

}  // namespace stridecam::protocol
