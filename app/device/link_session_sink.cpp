#include "app/device/link_session_sink.hpp"

#include "app/protocol/packet_codec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stridecam::protocol {

FrameSample frame_sample_from(const SegmentAngles& angles, std::uint32_t frame,
                              std::uint64_t sensor_time_us, bool valid, float fit) {
  FrameSample s;
  s.frame = frame;
  s.sensor_time_us = sensor_time_us;
  s.valid = valid;
  s.fit = fit;
  static_assert(kSegmentCount == kSegmentAngleChannels);
  for (int c = 0; c < kSegmentAngleChannels; ++c)
    s.segment_deg[static_cast<std::size_t>(c)] = segment_angle(angles, c);
  return s;
}

namespace {

std::uint32_t to_u32(double v, double scale) {
  return std::isfinite(v) && v > 0 ? static_cast<std::uint32_t>(std::lround(v * scale)) : 0;
}

stridecam_link_Side side_message(Side side) {
  return side == kRight ? stridecam_link_Side_SIDE_RIGHT : stridecam_link_Side_SIDE_LEFT;
}

}  // namespace

stridecam_link_GaitEvent gait_event_message(const GaitEvent& event, double session_time_s,
                                            std::uint32_t frame) {
  stridecam_link_GaitEvent m = stridecam_link_GaitEvent_init_zero;
  m.side = side_message(event.side);
  m.kind = event.type == GaitEventType::kFootStrike ? stridecam_link_GaitEvent_Kind_KIND_FOOT_STRIKE
                                                    : stridecam_link_GaitEvent_Kind_KIND_TOE_OFF;
  m.frame = frame;
  m.time_us =
      session_time_s > 0 ? static_cast<std::uint64_t>(std::llround(session_time_s * 1e6)) : 0;
  return m;
}

stridecam_link_StrideParameters stride_message(const Stride& stride, double session_strike_s,
                                               std::uint32_t stride_index) {
  stridecam_link_StrideParameters m = stridecam_link_StrideParameters_init_zero;
  m.stride_index = stride_index;
  m.side = side_message(stride.side);
  m.start_time_us =
      session_strike_s > 0 ? static_cast<std::uint64_t>(std::llround(session_strike_s * 1e6)) : 0;
  m.duration_us = to_u32(stride.stride_time_s, 1e6);
  m.contact_time_us = to_u32(stride.contact_time_s, 1e6);
  m.flight_time_us = to_u32(stride.flight_time_s, 1e6);
  m.cadence_centi_spm = to_u32(120.0 / stride.stride_time_s, 100.0);
  m.stride_length_mm = to_u32(stride.stride_length_m, 1000.0);
  m.duty_factor_permille = to_u32(stride.contact_time_s / stride.stride_time_s, 1000.0);
  if (std::isfinite(stride.stride_angle_deg))
    m.stride_angle_cdeg = static_cast<std::int32_t>(std::lround(stride.stride_angle_deg * 100.0));
  return m;
}

stridecam_link_SideSummary side_summary_message(const StrideMeans& means) {
  stridecam_link_SideSummary m = stridecam_link_SideSummary_init_zero;
  m.strides = static_cast<std::uint32_t>(means.strides);
  m.stride_frequency_mhz = to_u32(means.stride_frequency_hz, 1000.0);
  m.cadence_centi_spm = to_u32(means.cadence_spm, 100.0);
  m.contact_time_us = to_u32(means.contact_time_s, 1e6);
  m.flight_time_us = to_u32(means.flight_time_s, 1e6);
  m.duty_factor_permille = to_u32(means.duty_factor, 1000.0);
  return m;
}

LinkSessionSink::LinkSessionSink(LinkStreamer& streamer, const LinkSessionSettings& settings)
    : streamer_(streamer), settings_(settings) {}

std::uint64_t LinkSessionSink::session_time_us(std::int64_t timestamp_ns) const {
  const std::int64_t since_ns = timestamp_ns - first_timestamp_ns_;
  return since_ns > 0 ? static_cast<std::uint64_t>(since_ns / 1000) : 0;
}

double LinkSessionSink::session_time_s(double sensor_time_s) const {
  return std::max(0.0, sensor_time_s - static_cast<double>(first_timestamp_ns_) * 1e-9);
}

void LinkSessionSink::on_gait_event(const GaitEvent& event) {
  if (!have_first_frame_) return;
  ++gait_events_;
  const double frame = std::floor(event.frame) - static_cast<double>(first_sequence_);
  streamer_.post_gait_event(gait_event_message(event, session_time_s(event.time_s),
                                               frame > 0 ? static_cast<std::uint32_t>(frame) : 0));
}

void LinkSessionSink::on_stride(const Stride& stride) {
  if (!have_first_frame_) return;
  stride_totals_.add(stride);
  streamer_.post_stride(stride_message(stride, session_time_s(stride.strike_s), strides_++));
}

void LinkSessionSink::on_session_start(const device::SessionStartInfo& info) {
  streamer_.configure({.baud = settings_.baud, .fps = info.fps});
  have_first_frame_ = false;
  frames_ = valid_frames_ = 0;
  last_time_us_ = 0;
  gait_events_ = strides_ = 0;
  stride_totals_.clear();

  stridecam_link_SessionStart start = stridecam_link_SessionStart_init_zero;
  // Cut to the protocol's 24 bytes at a character boundary, never mid-character.
  set_wire_string(start.device_id, settings_.device_id);
  set_wire_string(start.firmware_version, STRIDECAM_VERSION);
  start.fps_milli = static_cast<std::uint32_t>(std::lround(info.fps * 1000.0));
  start.processing_width_px = static_cast<std::uint32_t>(info.width);
  start.processing_height_px = static_cast<std::uint32_t>(info.height);
  start.session_id = info.session_number;
  start.has_body_model = true;
  start.body_model.segment_count = kSegmentCount;
  start.body_model.subject_height_mm = settings_.subject_height_mm;
  streamer_.post_session_start(start);
}

void LinkSessionSink::on_frame(const device::FrameResult& result) {
  if (!have_first_frame_) {
    have_first_frame_ = true;
    first_sequence_ = result.sequence;
    first_timestamp_ns_ = result.timestamp_ns;
  }
  const auto frame = static_cast<std::uint32_t>(result.sequence - first_sequence_);
  last_time_us_ = session_time_us(result.timestamp_ns);
  ++frames_;
  if (result.valid) ++valid_frames_;
  streamer_.post_frame(
      frame_sample_from(result.angles, frame, last_time_us_, result.valid, result.fit));
}

void LinkSessionSink::on_event(const device::DeviceEvent& event) {
  if (event.code != StatusCode::kOk) streamer_.note_error(static_cast<std::uint32_t>(event.code));
}

void LinkSessionSink::on_status(const device::PipelineCounters& counters) {
  streamer_.set_pipeline_frames_dropped(
      static_cast<std::uint32_t>(counters.frames_dropped_full + counters.camera_dropped));
}

void LinkSessionSink::on_session_end(const device::SessionSummary& summary) {
  on_status(summary.counters);
  stridecam_link_SessionSummary out = stridecam_link_SessionSummary_init_zero;
  out.frames = frames_;
  out.valid_frames = valid_frames_;
  out.has_both = out.has_right = out.has_left = true;
  out.both = side_summary_message(stride_totals_.means(std::nullopt));
  out.right = side_summary_message(stride_totals_.means(kRight));
  out.left = side_summary_message(stride_totals_.means(kLeft));
  streamer_.post_summary(out, last_time_us_);
}

}  // namespace stridecam::protocol
