// The pipeline's side of the link. The pipeline thread posts session start,
// frames, gait events, strides and the summary; each is encoded at once
// (nanopb into a fixed buffer) and put on one of two fixed queues that the
// LinkWriter thread drains: control packets (never dropped by design) go
// first, frame packets fill what the link has left. Posting never blocks and
// never allocates: when the frame queue is full the frames are dropped and
// counted, so the camera pipeline never waits on the link.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>

#include "app/protocol/frame_packer.hpp"
#include "app/protocol/frame_sample.hpp"
#include "app/protocol/link_budget.hpp"
#include "app/protocol/link_counters.hpp"
#include "app/protocol/packet_queue.hpp"
#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

class LinkStreamer {
 public:
  static constexpr std::size_t kFrameQueueCapacity = 32;
  static constexpr std::size_t kControlQueueCapacity = 64;
  static constexpr std::uint64_t kStatusPeriodUs = 1'000'000;

  // Plans the link for this baud rate and frame rate and zeroes the counters
  // (they count one session); call before a session's first post.
  void configure(const LinkBudgetConfig& budget);
  const LinkPlan& plan() const { return packer_.plan(); }

  // --- pipeline thread ---
  // protocol_version, link_baud and the frame-mode fields are filled in here.
  void post_session_start(stridecam_link_SessionStart start);
  // Also posts a status packet once per second of sensor time.
  void post_frame(const FrameSample& sample);
  void post_gait_event(const stridecam_link_GaitEvent& event);
  void post_stride(const stridecam_link_StrideParameters& stride);
  void post_status(std::uint64_t uptime_us, bool after_frames = false);
  // Sends the open batch, then a final status and the summary (with the
  // final link counters filled in) after every frame already queued.
  void post_summary(stridecam_link_SessionSummary summary, std::uint64_t uptime_us);
  void note_pipeline_frame_dropped() { counters_.pipeline_frames_dropped.fetch_add(1); }
  void set_pipeline_frames_dropped(std::uint32_t frames) {
    counters_.pipeline_frames_dropped.store(frames);
  }
  void note_error(std::uint32_t code);
  void set_soc_temperature_cdeg(std::optional<std::int32_t> cdeg);

  // --- writer thread ---
  PacketQueue<kControlQueueCapacity>& control_queue() { return control_queue_; }
  PacketQueue<kFrameQueueCapacity>& frame_queue() { return frame_queue_; }

  LinkCounters& counters() { return counters_; }
  const LinkCounters& counters() const { return counters_; }

 private:
  void post_control(const stridecam_link_Packet& packet, bool after_frames = false);
  void post_frames(const stridecam_link_Packet& packet, std::uint32_t frames);
  std::optional<std::size_t> encode(const stridecam_link_Packet& packet);

  FramePacker packer_;
  LinkCounters counters_;
  std::uint32_t baud_ = 0;
  bool have_status_time_ = false;
  std::uint64_t last_status_time_us_ = 0;
  std::atomic<bool> has_temperature_{false};
  std::atomic<std::int32_t> temperature_cdeg_{0};
  std::array<std::uint8_t, kMaxPayloadBytes> scratch_{};
  PacketQueue<kControlQueueCapacity> control_queue_;
  PacketQueue<kFrameQueueCapacity> frame_queue_;
};

}  // namespace stridecam::protocol
