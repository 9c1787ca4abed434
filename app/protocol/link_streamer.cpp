#include "app/protocol/link_streamer.hpp"

#include "app/protocol/packet_codec.hpp"

namespace stridecam::protocol {
namespace {

// LinkStatus.last_error_code values raised by the link itself.
constexpr std::uint32_t kErrorEncodeFailed = 1;

}  // namespace

void LinkStreamer::configure(const LinkBudgetConfig& budget) {
  baud_ = budget.baud;
  packer_.configure(plan_link(budget));
  have_status_time_ = false;
  counters_.reset();
}

std::optional<std::size_t> LinkStreamer::encode(const stridecam_link_Packet& packet) {
  const auto length = encode_packet(packet, scratch_);
  if (!length) note_error(kErrorEncodeFailed);
  return length;
}

void LinkStreamer::post_control(const stridecam_link_Packet& packet, bool after_frames) {
  const auto length = encode(packet);
  if (!length) return;
  if (!push_packet(control_queue_, std::span(scratch_.data(), *length), 0, after_frames)) {
    counters_.control_packets_dropped.fetch_add(1);
  }
}

void LinkStreamer::post_frames(const stridecam_link_Packet& packet, std::uint32_t frames) {
  const auto length = encode(packet);
  if (!length || !push_packet(frame_queue_, std::span(scratch_.data(), *length),
                              static_cast<std::uint16_t>(frames))) {
    counters_.frames_dropped.fetch_add(frames);
    if (length) counters_.link_overruns.fetch_add(1);
  }
}

void LinkStreamer::post_session_start(stridecam_link_SessionStart start) {
  const LinkPlan& p = plan();
  start.protocol_version = stridecam_link_ProtocolVersion_PROTOCOL_VERSION_CURRENT;
  start.angle_unit = stridecam_link_AngleUnit_ANGLE_UNIT_CENTIDEGREE;
  start.angle_convention = stridecam_link_AngleConvention_ANGLE_CONVENTION_SAGITTAL_RUNNER_FRAME_V1;
  start.link_baud = baud_;
  start.frame_mode = p.mode;
  start.frame_decimation = p.decimation;
  start.frames_per_batch = p.frames_per_batch;
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_session_start_tag;
  packet.body.session_start = start;
  post_control(packet);
}

void LinkStreamer::post_frame(const FrameSample& sample) {
  counters_.frames_captured.fetch_add(1);
  const bool kept =
      packer_.add(sample, [this](const stridecam_link_Packet& packet, std::uint32_t frames) {
        post_frames(packet, frames);
      });
  if (!kept) counters_.frames_decimated.fetch_add(1);

  if (!have_status_time_) {
    have_status_time_ = true;
    last_status_time_us_ = sample.sensor_time_us;
  } else if (sample.sensor_time_us - last_status_time_us_ >= kStatusPeriodUs) {
    last_status_time_us_ = sample.sensor_time_us;
    post_status(sample.sensor_time_us);
  }
}

void LinkStreamer::post_gait_event(const stridecam_link_GaitEvent& event) {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_gait_event_tag;
  packet.body.gait_event = event;
  post_control(packet);
}

void LinkStreamer::post_stride(const stridecam_link_StrideParameters& stride) {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_stride_tag;
  packet.body.stride = stride;
  post_control(packet);
}

void LinkStreamer::post_status(std::uint64_t uptime_us, bool after_frames) {
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_status_tag;
  packet.body.status = counters_.snapshot(uptime_us);
  packet.body.status.has_soc_temperature_cdeg = has_temperature_.load();
  packet.body.status.soc_temperature_cdeg = temperature_cdeg_.load();
  post_control(packet, after_frames);
}

void LinkStreamer::post_summary(stridecam_link_SessionSummary summary, std::uint64_t uptime_us) {
  packer_.flush([this](const stridecam_link_Packet& packet, std::uint32_t frames) {
    post_frames(packet, frames);
  });
  post_status(uptime_us, true);
  stridecam_link_Packet packet = stridecam_link_Packet_init_zero;
  packet.which_body = stridecam_link_Packet_summary_tag;
  packet.body.summary = summary;
  packet.body.summary.has_link = true;
  packet.body.summary.link = counters_.snapshot(uptime_us);
  packet.body.summary.link.has_soc_temperature_cdeg = has_temperature_.load();
  packet.body.summary.link.soc_temperature_cdeg = temperature_cdeg_.load();
  post_control(packet, true);
}

void LinkStreamer::note_error(std::uint32_t code) {
  counters_.error_count.fetch_add(1);
  counters_.last_error_code.store(code);
}

void LinkStreamer::set_soc_temperature_cdeg(std::optional<std::int32_t> cdeg) {
  temperature_cdeg_.store(cdeg.value_or(0));
  has_temperature_.store(cdeg.has_value());
}

}  // namespace stridecam::protocol
