// Builds link byte streams from packets the way the device's writer does
// (sequence numbers in wire order), for tests and capture fixtures.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "app/protocol/link_frame.hpp"
#include "app/protocol/packet_codec.hpp"

namespace stridecam::protocol::testing {

inline std::vector<std::uint8_t> payload_of(const stridecam_link_Packet& packet) {
  std::vector<std::uint8_t> payload(kMaxPayloadBytes);
  payload.resize(encode_packet(packet, payload).value());
  return payload;
}

class StreamBuilder {
 public:
  // Returns the wire frame it appended.
  std::vector<std::uint8_t> append(const stridecam_link_Packet& packet) {
    const auto payload = payload_of(packet);
    std::vector<std::uint8_t> wire(kMaxWireFrameBytes);
    wire.resize(write_link_frame(sequence_++, payload, wire).value());
    bytes_.insert(bytes_.end(), wire.begin(), wire.end());
    return wire;
  }
  std::vector<std::uint8_t> append_payload(std::span<const std::uint8_t> payload) {
    std::vector<std::uint8_t> wire(kMaxWireFrameBytes);
    wire.resize(write_link_frame(sequence_++, payload, wire).value());
    bytes_.insert(bytes_.end(), wire.begin(), wire.end());
    return wire;
  }
  // The next frame gets this sequence number (a gap, a repeat, a restart).
  void set_sequence(std::uint32_t sequence) { sequence_ = sequence; }
  std::uint32_t next_sequence() const { return sequence_; }
  void append_raw(const std::vector<std::uint8_t>& bytes) {
    bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::uint32_t sequence_ = 0;
  std::vector<std::uint8_t> bytes_{kFrameDelimiter};  // the writer opens with a delimiter
};

}  // namespace stridecam::protocol::testing
