// The queues of encoded packets between the pipeline thread and the link
// writer thread: the shared lock-free SPSC ring (app/common) of QueuedPacket.
// The producer never waits; a full queue rejects the packet (the caller
// counts it). Packets are written and read in place, never copied whole.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "app/common/spsc_queue.hpp"
#include "app/protocol/link_frame.hpp"

namespace stridecam::protocol {

struct QueuedPacket {
  std::uint16_t payload_length = 0;
  std::uint16_t frames = 0;   // camera frames carried (0 for events, strides, status)
  bool after_frames = false;  // the writer sends the frames queued before it first (summary)
  std::array<std::uint8_t, kMaxPayloadBytes> payload{};

  std::span<const std::uint8_t> bytes() const { return {payload.data(), payload_length}; }
};

// Consumer side: front() (nullptr when empty, valid until pop()) and pop().
template <std::size_t Capacity>
using PacketQueue = SpscQueue<QueuedPacket, Capacity>;

// Producer side: copies `payload` into the next slot. False when full.
template <std::size_t Capacity>
bool push_packet(PacketQueue<Capacity>& queue, std::span<const std::uint8_t> payload,
                 std::uint16_t frames, bool after_frames = false) {
  QueuedPacket* slot = queue.claim();
  if (slot == nullptr) return false;
  slot->payload_length = static_cast<std::uint16_t>(payload.size());
  slot->frames = frames;
  slot->after_frames = after_frames;
  for (std::size_t i = 0; i < payload.size(); ++i)
    slot->payload[i] = payload[i];
  queue.commit();
  return true;
}

}  // namespace stridecam::protocol
