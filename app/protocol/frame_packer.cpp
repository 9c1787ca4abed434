#include "app/protocol/frame_packer.hpp"

namespace stridecam::protocol {

void FramePacker::configure(const LinkPlan& plan) {
  plan_ = plan;
  if (plan_.decimation < 1) plan_.decimation = 1;
  if (plan_.frames_per_batch > kMaxBatchEntries) plan_.frames_per_batch = kMaxBatchEntries;
  have_origin_ = false;
  batch_entries_ = 0;
  packet_ = stridecam_link_Packet_init_zero;
}

bool FramePacker::keeps(std::uint32_t frame) {
  if (!have_origin_) {
    have_origin_ = true;
    origin_frame_ = frame;
  }
  return (frame - origin_frame_) % plan_.decimation == 0;
}

void FramePacker::fill_frame(const FrameSample& sample) {
  packet_ = stridecam_link_Packet_init_zero;
  packet_.which_body = stridecam_link_Packet_frame_tag;
  stridecam_link_FrameAngles& f = packet_.body.frame;
  f.frame = sample.frame;
  f.sensor_time_us = sample.sensor_time_us;
  f.valid = sample.valid;
  f.segment_cdeg_count = sample.valid ? kSegmentCount : 0;
  for (pb_size_t i = 0; i < f.segment_cdeg_count; ++i) {
    f.segment_cdeg[i] = to_centidegrees(sample.segment_deg[i]);
  }
  f.has_fit_percent = sample.valid;
  f.fit_percent = sample.valid ? to_fit_percent(sample.fit) : 0;
}

std::uint32_t FramePacker::next_batch_frame() const {
  const stridecam_link_FrameBatch& b = packet_.body.frame_batch;
  return b.first_frame + b.entry_count * b.frame_step;
}

void FramePacker::append_to_batch(const FrameSample& sample) {
  stridecam_link_FrameBatch& b = packet_.body.frame_batch;
  if (batch_entries_ == 0) {
    packet_ = stridecam_link_Packet_init_zero;
    packet_.which_body = stridecam_link_Packet_frame_batch_tag;
    b.first_frame = sample.frame;
    b.frame_step = plan_.decimation;
    b.first_sensor_time_us = sample.sensor_time_us;
  } else {
    // Sensor time never runs backwards; clamp so a glitch cannot wrap the delta.
    const std::uint64_t delta = sample.sensor_time_us > last_entry_time_us_
                                    ? sample.sensor_time_us - last_entry_time_us_
                                    : 0;
    b.sensor_time_delta_us[b.sensor_time_delta_us_count++] =
        delta > UINT32_MAX ? UINT32_MAX : static_cast<std::uint32_t>(delta);
  }
  last_entry_time_us_ = sample.sensor_time_us;
  if (sample.valid) {
    b.valid_mask |= 1U << b.entry_count;
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
      b.segment_cdeg[b.segment_cdeg_count++] = to_centidegrees(sample.segment_deg[i]);
    }
    b.fit_percent[b.fit_percent_count++] = to_fit_percent(sample.fit);
  }
  ++b.entry_count;
  batch_entries_ = b.entry_count;
}

}  // namespace stridecam::protocol
