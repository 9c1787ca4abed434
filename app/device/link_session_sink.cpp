#include "app/device/link_session_sink.hpp"

#include <cmath>
#include <cstdio>

namespace stridecam::protocol {

FrameSample frame_sample_from(const SegmentAngles& angles, std::uint32_t frame,
                              std::uint64_t sensor_time_us, bool valid) {
  FrameSample s;
  s.frame = frame;
  s.sensor_time_us = sensor_time_us;
  s.valid = valid;
  s.segment_deg = {angles.trunk_deg,        angles.pelvis_deg,        angles.thigh_deg[kRight],
                   angles.thigh_deg[kLeft], angles.shank_deg[kRight], angles.shank_deg[kLeft],
                   angles.foot_deg[kRight], angles.foot_deg[kLeft]};
  return s;
}

LinkSessionSink::LinkSessionSink(LinkStreamer& streamer, const LinkSessionSettings& settings)
    : streamer_(streamer), settings_(settings) {}

std::uint64_t LinkSessionSink::session_time_us(std::int64_t timestamp_ns) const {
  const std::int64_t since_ns = timestamp_ns - first_timestamp_ns_;
  return since_ns > 0 ? static_cast<std::uint64_t>(since_ns / 1000) : 0;
}

void LinkSessionSink::on_session_start(const device::SessionStartInfo& info) {
  streamer_.configure({.baud = settings_.baud, .fps = info.fps});
  have_first_frame_ = false;
  frames_ = valid_frames_ = 0;
  last_time_us_ = 0;

  stridecam_link_SessionStart start = stridecam_link_SessionStart_init_zero;
  std::snprintf(start.device_id, sizeof start.device_id, "%s", settings_.device_id);
  std::snprintf(start.firmware_version, sizeof start.firmware_version, "%s", STRIDECAM_VERSION);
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
  streamer_.post_frame(frame_sample_from(result.angles, frame, last_time_us_, result.valid));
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
  streamer_.post_summary(out, last_time_us_);
}

}  // namespace stridecam::protocol
