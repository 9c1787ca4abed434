// Turns a byte stream (serial port, pty, capture file) back into Packets. It
// never trusts the bytes: a frame is believed only when its COBS block is
// well formed, its CRC-32 matches, its version is known, nanopb decodes the
// payload and the Packet passes is_well_formed(). Everything else is counted
// and skipped up to the next delimiter. Fixed memory, no allocation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "app/protocol/link_frame.hpp"
#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

struct DecoderCounters {
  std::uint64_t bytes = 0;
  std::uint64_t packets = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t malformed_frames = 0;    // bad COBS, too short
  std::uint64_t oversize_frames = 0;     // longer than any valid frame
  std::uint64_t version_mismatches = 0;  // CRC good, unknown protocol version
  std::uint64_t decode_errors = 0;       // CRC good, payload not a valid Packet
  std::uint64_t resyncs = 0;             // rejected frames, each skipped to the next delimiter
  std::uint64_t bytes_skipped = 0;       // bytes of rejected frames and of the join
  std::uint64_t packets_missed = 0;      // sequence-number gaps (mod 256)
};

enum class DecodeEvent : std::uint8_t {
  kNone,         // byte consumed, nothing complete yet
  kPacket,       // packet() holds a new packet
  kJoinSkipped,  // bytes before the first delimiter were not a frame (joined mid-stream)
  kCrcError,
  kMalformedFrame,
  kOversizeFrame,
  kVersionMismatch,
  kDecodeError,
};

class StreamDecoder {
 public:
  DecodeEvent push(std::uint8_t byte);

  // Feeds a chunk; calls on_packet(const Packet&, sequence) for each packet
  // and on_error(DecodeEvent, stream offset of the delimiter) for each
  // rejected frame.
  template <typename OnPacket, typename OnError>
  void feed(std::span<const std::uint8_t> bytes, OnPacket&& on_packet, OnError&& on_error) {
    for (std::uint8_t b : bytes) {
      const DecodeEvent event = push(b);
      if (event == DecodeEvent::kPacket) {
        on_packet(packet_, sequence_);
      } else if (event != DecodeEvent::kNone) {
        on_error(event, counters_.bytes - 1);
      }
    }
  }
  template <typename OnPacket>
  void feed(std::span<const std::uint8_t> bytes, OnPacket&& on_packet) {
    feed(bytes, on_packet, [](DecodeEvent, std::uint64_t) {});
  }

  const stridecam_link_Packet& packet() const { return packet_; }
  std::uint8_t sequence() const { return sequence_; }
  const DecoderCounters& counters() const { return counters_; }

 private:
  DecodeEvent finish_block();
  DecodeEvent reject(DecodeEvent event, std::uint64_t& counter);

  std::array<std::uint8_t, kMaxEncodedFrameBytes> block_{};
  std::array<std::uint8_t, kMaxRawFrameBytes> scratch_{};
  std::size_t block_length_ = 0;
  bool block_overflowed_ = false;
  bool seen_delimiter_ = false;  // before the first delimiter we may have joined mid-frame
  bool have_sequence_ = false;
  std::uint8_t sequence_ = 0;
  stridecam_link_Packet packet_ = stridecam_link_Packet_init_zero;
  DecoderCounters counters_;
};

}  // namespace stridecam::protocol
