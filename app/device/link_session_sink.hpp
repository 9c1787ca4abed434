// The serial link as the device pipeline's SessionSink (app/device): turns
// what the pipeline reports into link packets on a LinkStreamer. Runs on the
// sink's own worker thread, which is then the streamer's single producer; a
// LinkWriter drains the streamer into the port.
#pragma once

#include <cstdint>

#include "app/device/session_sink.hpp"
#include "app/protocol/link_streamer.hpp"

namespace stridecam::protocol {

struct LinkSessionSettings {
  std::uint32_t baud = 115200;
  const char* device_id = "stridecam";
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

 private:
  std::uint64_t session_time_us(std::int64_t timestamp_ns) const;

  LinkStreamer& streamer_;
  LinkSessionSettings settings_;
  bool have_first_frame_ = false;
  std::uint64_t first_sequence_ = 0;
  std::int64_t first_timestamp_ns_ = 0;
  std::uint32_t frames_ = 0;
  std::uint32_t valid_frames_ = 0;
  std::uint64_t last_time_us_ = 0;
};

// Contract order on the wire: trunk, pelvis, r_thigh, l_thigh, r_shank,
// l_shank, r_foot, l_foot.
FrameSample frame_sample_from(const SegmentAngles& angles, std::uint32_t frame,
                              std::uint64_t sensor_time_us, bool valid);

}  // namespace stridecam::protocol
