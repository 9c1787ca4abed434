// How frame angles fit the link. Capacity is baud / 10 bytes/s (8N1). Events,
// strides and status have a reserve sized for the fastest cadence the device
// expects; frames get the rest of the budget, first at full rate (one packet
// per frame), else batched (up to 8 frames per packet saves the per-packet
// overhead), else decimated (every n-th frame, batched). Packet sizes are
// measured by encoding worst-case probe packets, so the plan holds for any
// real session (frame numbers up to 2^21, times up to 2^35 us, angles +-180,
// sequence numbers up to 2^28).
#pragma once

#include <cstdint>

#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

struct LinkBudgetConfig {
  std::uint32_t baud = 115200;
  double fps = 120.0;
  double budget_fraction = 0.8;  // share of capacity the whole stream may use
  double max_steps_per_s = 4.0;  // 240 steps/min: sizes the event/stride reserve
  double status_per_s = 1.0;
};

struct LinkPlan {
  stridecam_link_FrameMode mode = stridecam_link_FrameMode_FRAME_MODE_FULL_RATE;
  std::uint32_t decimation = 1;        // every n-th frame is sent
  std::uint32_t frames_per_batch = 1;  // frames per packet (1 = FrameAngles packets)
  std::uint32_t capacity_bytes_per_s = 0;
  std::uint32_t budget_bytes_per_s = 0;
  std::uint32_t control_reserve_bytes_per_s = 0;
  std::uint32_t frame_bytes_per_s = 0;  // worst case under this plan
  bool fits = true;                     // false: even the coarsest decimation exceeds the budget
};

// Wire bytes (framing included) of the worst-case probe packets.
std::uint32_t worst_frame_angles_wire_bytes();
std::uint32_t worst_frame_batch_wire_bytes(std::uint32_t entries, std::uint32_t frame_step,
                                           double fps);
std::uint32_t worst_gait_event_wire_bytes();
std::uint32_t worst_stride_wire_bytes();
std::uint32_t worst_status_wire_bytes();

LinkPlan plan_link(const LinkBudgetConfig& config);

}  // namespace stridecam::protocol
