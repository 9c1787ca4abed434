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
  if (have_sequence_) {
    counters_.packets_missed += static_cast<std::uint8_t>(frame.sequence - sequence_ - 1U);
  }
  have_sequence_ = true;
  sequence_ = frame.sequence;
  ++counters_.packets;
  return DecodeEvent::kPacket;
}

}  // namespace stridecam::protocol
