// Turns a byte stream (serial port, pty, capture file) back into Packets. It
// never trusts the bytes: a frame is believed only when its COBS block is
// well formed, its CRC-32 matches, its version is known, nanopb decodes the
// payload and the Packet passes is_well_formed(). Everything else is counted
// and skipped up to the next delimiter. Fixed memory, no allocation.
//
// Sequence numbers (Packet.sequence, 32 bits; the header byte alone for
// older devices) are tracked in full: a gap counts exactly the packets lost,
// a packet seen before is a duplicate and never handed out again, a packet
// that fills an earlier gap is late (reordered) and is handed out, and a jump
// back beyond the reorder window is a new stream (the device restarted).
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
  std::uint64_t packets_missed = 0;      // sequence-number gaps, net of late packets
  std::uint64_t duplicates = 0;          // packets received before, not handed out again
  std::uint64_t late_packets = 0;        // out of order: filled a gap counted before
  std::uint64_t sequence_restarts = 0;   // sequence jumped back: a new stream began
  std::uint64_t truncated_frames = 0;    // input ended inside a frame (finish())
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
  kDuplicate,        // a packet received before: counted, not handed out
  kLatePacket,       // packet() holds a packet that arrived after later ones
  kSequenceRestart,  // packet() holds the first packet of a new stream
  kTruncatedFrame,   // finish(): the input ended inside a frame
};

// True for the events that leave a packet in packet().
constexpr bool has_packet(DecodeEvent event) {
  return event == DecodeEvent::kPacket || event == DecodeEvent::kLatePacket ||
         event == DecodeEvent::kSequenceRestart;
}

class StreamDecoder {
 public:
  DecodeEvent push(std::uint8_t byte);
  // The input has ended: a frame still open (no delimiter yet) is counted as
  // truncated and dropped. Returns kTruncatedFrame or kNone.
  DecodeEvent finish();

  // Feeds a chunk; calls on_packet(const Packet&, sequence) for each packet
  // handed out and on_error(DecodeEvent, stream offset of the delimiter) for
  // every other event: rejected frames, duplicates, and (after on_packet)
  // late packets and restarts.
  template <typename OnPacket, typename OnError>
  void feed(std::span<const std::uint8_t> bytes, OnPacket&& on_packet, OnError&& on_error) {
    for (std::uint8_t b : bytes) {
      const DecodeEvent event = push(b);
      if (event == DecodeEvent::kNone) continue;
      if (has_packet(event)) on_packet(packet_, last_sequence_);
      if (event != DecodeEvent::kPacket) on_error(event, counters_.bytes - 1);
    }
  }
  template <typename OnPacket>
  void feed(std::span<const std::uint8_t> bytes, OnPacket&& on_packet) {
    feed(bytes, on_packet, [](DecodeEvent, std::uint64_t) {});
  }

  const stridecam_link_Packet& packet() const { return packet_; }
  // The sequence number of the packet in packet() (of the last duplicate
  // after kDuplicate).
  std::uint32_t sequence() const { return last_sequence_; }
  const DecoderCounters& counters() const { return counters_; }

 private:
  DecodeEvent finish_block();
  DecodeEvent reject(DecodeEvent event, std::uint64_t& counter);
  DecodeEvent track_sequence(std::uint32_t sequence);
  std::uint32_t full_sequence(std::uint8_t header_sequence) const;

  // Reorder window: bit i set = sequence highest_ - i has been received (or
  // lies before the stream's first packet).
  static constexpr std::uint32_t kReorderWindow = 64;

  std::array<std::uint8_t, kMaxEncodedFrameBytes> block_{};
  std::array<std::uint8_t, kMaxRawFrameBytes> scratch_{};
  std::size_t block_length_ = 0;
  bool block_overflowed_ = false;
  bool seen_delimiter_ = false;  // before the first delimiter we may have joined mid-frame
  bool have_sequence_ = false;
  std::uint32_t highest_ = 0;        // highest sequence number received
  std::uint64_t received_mask_ = 0;  // reorder window below highest_
  std::uint32_t last_sequence_ = 0;
  stridecam_link_Packet packet_ = stridecam_link_Packet_init_zero;
  DecoderCounters counters_;
};

}  // namespace stridecam::protocol
