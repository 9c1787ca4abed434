// Fixed-capacity single-producer/single-consumer queue of encoded packets
// between the pipeline thread and the link writer thread. Lock-free: the
// producer never waits; a full queue rejects the packet (the caller counts it).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

#include "app/protocol/link_frame.hpp"

namespace stridecam::protocol {

struct QueuedPacket {
  std::uint16_t payload_length = 0;
  std::uint16_t frames = 0;   // camera frames carried (0 for events, strides, status)
  bool after_frames = false;  // the writer sends the frames queued before it first (summary)
  std::array<std::uint8_t, kMaxPayloadBytes> payload{};

  std::span<const std::uint8_t> bytes() const { return {payload.data(), payload_length}; }
};

template <std::size_t Capacity>
class PacketQueue {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "capacity: a power of two");

 public:
  // Producer side. False when full.
  bool try_push(std::span<const std::uint8_t> payload, std::uint16_t frames,
                bool after_frames = false) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) return false;
    QueuedPacket& slot = slots_[head % Capacity];
    slot.payload_length = static_cast<std::uint16_t>(payload.size());
    slot.frames = frames;
    slot.after_frames = after_frames;
    for (std::size_t i = 0; i < payload.size(); ++i)
      slot.payload[i] = payload[i];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side: the oldest packet, or nullptr; stays valid until pop().
  const QueuedPacket* front() const {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return nullptr;
    return &slots_[tail % Capacity];
  }
  void pop() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

  std::size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }

 private:
  std::array<QueuedPacket, Capacity> slots_{};
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace stridecam::protocol
