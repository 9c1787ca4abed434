#include "app/protocol/stream_decoder.hpp"

#include "app/protocol/packet_codec.hpp"

namespace stridecam::protocol {

DecodeEvent StreamDecoder::push(std::uint8_t byte) {
  ++counters_.bytes;
  if (byte != kFrameDelimiter) {
    if (block_length_ < block_.size()) {
      block_[block_length_++] = byte;
    } else {
      block_overflowed_ = true;
      ++counters_.bytes_skipped;
    }
    return DecodeEvent::kNone;
  }
  const DecodeEvent event = finish_block();
  block_length_ = 0;
  block_overflowed_ = false;
  seen_delimiter_ = true;
  return event;
}

DecodeEvent StreamDecoder::reject(DecodeEvent event, std::uint64_t& counter) {
  counters_.bytes_skipped += block_length_ + 1;
  if (!seen_delimiter_) return DecodeEvent::kJoinSkipped;  // a partial frame, not corruption
  ++counter;
  ++counters_.resyncs;
  return event;
}

DecodeEvent StreamDecoder::finish_block() {
  if (block_overflowed_) return reject(DecodeEvent::kOversizeFrame, counters_.oversize_frames);
  if (block_length_ == 0) return DecodeEvent::kNone;  // back-to-back delimiters

  const ParsedFrame frame = parse_link_frame(std::span(block_.data(), block_length_), scratch_);
  switch (frame.error) {
    case FrameError::kNone:
      break;
    case FrameError::kBadCrc:
      return reject(DecodeEvent::kCrcError, counters_.crc_errors);
    case FrameError::kUnknownVersion:
      return reject(DecodeEvent::kVersionMismatch, counters_.version_mismatches);
    case FrameError::kTooLong:
      return reject(DecodeEvent::kOversizeFrame, counters_.oversize_frames);
    case FrameError::kMalformedCobs:
    case FrameError::kTooShort:
      return reject(DecodeEvent::kMalformedFrame, counters_.malformed_frames);
  }
  if (!decode_packet(frame.payload, packet_)) {
    return reject(DecodeEvent::kDecodeError, counters_.decode_errors);
  }
  std::uint32_t sequence = full_sequence(frame.sequence);
  if (packet_.has_sequence) {
    // The header byte and the field are two copies of the same number.
    if (static_cast<std::uint8_t>(packet_.sequence) != frame.sequence) {
      return reject(DecodeEvent::kDecodeError, counters_.decode_errors);
    }
    sequence = packet_.sequence;
    // Framing, not content: the Packet handed out is what the device encoded.
    packet_.has_sequence = false;
    packet_.sequence = 0;
  }
  return track_sequence(sequence);
}

// A device older than Packet.sequence sends the header byte only: assume the
// smallest forward step that ends in that byte (a repeat of the last byte is
// a duplicate), so gaps count modulo 256 as they always have.
std::uint32_t StreamDecoder::full_sequence(std::uint8_t header_sequence) const {
  const auto step =
      static_cast<std::uint8_t>(header_sequence - static_cast<std::uint8_t>(highest_));
  return highest_ + step;
}

DecodeEvent StreamDecoder::track_sequence(std::uint32_t sequence) {
  last_sequence_ = sequence;
  // Unsigned differences: the 32-bit sequence may wrap.
  const std::uint32_t ahead = sequence - highest_;
  const std::uint32_t behind = highest_ - sequence;
  if (have_sequence_ && ahead != 0 && ahead < (1U << 31)) {
    counters_.packets_missed += ahead - 1;
    received_mask_ = ahead < kReorderWindow ? (received_mask_ << ahead) | 1U : 1U;
    highest_ = sequence;
    ++counters_.packets;
    return DecodeEvent::kPacket;
  }
  if (have_sequence_ && behind < kReorderWindow) {
    const std::uint64_t bit = std::uint64_t{1} << behind;
    if ((received_mask_ & bit) != 0) {
      ++counters_.duplicates;
      return DecodeEvent::kDuplicate;
    }
    received_mask_ |= bit;
    --counters_.packets_missed;  // counted as missed when the gap opened
    ++counters_.late_packets;
    ++counters_.packets;
    return DecodeEvent::kLatePacket;
  }
  const bool restart = have_sequence_;
  if (restart) ++counters_.sequence_restarts;
  have_sequence_ = true;
  highest_ = sequence;
  // No gap is known below the first packet: one from before it that shows up
  // now is not a late one (and counts as a duplicate).
  received_mask_ = ~std::uint64_t{0};
  ++counters_.packets;
  return restart ? DecodeEvent::kSequenceRestart : DecodeEvent::kPacket;
}

DecodeEvent StreamDecoder::finish() {
  const bool open_frame = block_length_ > 0 || block_overflowed_;
  const std::uint64_t bytes = block_length_;
  block_length_ = 0;
  block_overflowed_ = false;
  if (!open_frame) return DecodeEvent::kNone;
  counters_.bytes_skipped += bytes;
  if (!seen_delimiter_) return DecodeEvent::kNone;  // never saw a frame boundary: all join
  ++counters_.truncated_frames;
  return DecodeEvent::kTruncatedFrame;
}

}  // namespace stridecam::protocol
