// The serial link as the device pipeline's SessionSink (app/device): turns
// what the pipeline reports into link packets on a LinkStreamer. Runs on the
// sink's own worker thread, which is then the streamer's single producer; a
// LinkWriter drains the streamer into the port.
#pragma once

#include <cstdint>

#include "algo/gait/stride_totals.hpp"
#include "app/device/session_sink.hpp"
#include "app/protocol/link_streamer.hpp"

namespace stridecam::protocol {

struct LinkSessionSettings {
  std::uint32_t baud = 115200;
  const char* device_id = "stridecam";  // UTF-8, up to 24 bytes reach the wire
  std::uint32_t subject_height_mm = 0;  // 0 = not given
};

class LinkSessionSink final : public device::SessionSink {
 public:
  LinkSessionSink(LinkStreamer& streamer, const LinkSessionSettings& settings);

  void on_session_start(const device::SessionStartInfo& info) override;
  void on_frame(const device::FrameResult& result) override;
  void on_event(const device::DeviceEvent& event) override;
  void on_status(const device::PipelineCounters& counters) override;
  void on_session_end(const device::SessionSummary& summary) override;
  void on_gait_event(const GaitEvent& event) override;
  void on_stride(const Stride& stride) override;

  // What this session forwarded; read on another thread only once the sink
  // finished the session (SessionPipeline::wait_sinks_finished).
  std::uint32_t gait_events() const { return gait_events_; }
  std::uint32_t strides() const { return strides_; }

 private:
  std::uint64_t session_time_us(std::int64_t timestamp_ns) const;
  double session_time_s(double sensor_time_s) const;

  LinkStreamer& streamer_;
  LinkSessionSettings settings_;
  bool have_first_frame_ = false;
  std::uint64_t first_sequence_ = 0;
  std::int64_t first_timestamp_ns_ = 0;
  std::uint32_t frames_ = 0;
  std::uint32_t valid_frames_ = 0;
  std::uint64_t last_time_us_ = 0;
  std::uint32_t gait_events_ = 0;
  std::uint32_t strides_ = 0;
  StrideTotals stride_totals_;
};

// Contract order on the wire: trunk, pelvis, r_thigh, l_thigh, r_shank,
// l_shank, r_foot, l_foot; then the fit quality.
FrameSample frame_sample_from(const SegmentAngles& angles, std::uint32_t frame,
                              std::uint64_t sensor_time_us, bool valid, float fit);

// The live gait stage's output as link messages; times and frames already
// session-relative (seconds, frames). Unknown lengths and angles are 0.
stridecam_link_GaitEvent gait_event_message(const GaitEvent& event, double session_time_s,
                                            std::uint32_t frame);
stridecam_link_StrideParameters stride_message(const Stride& stride, double session_strike_s,
                                               std::uint32_t stride_index);
stridecam_link_SideSummary side_summary_message(const StrideMeans& means);

}  // namespace stridecam::protocol
