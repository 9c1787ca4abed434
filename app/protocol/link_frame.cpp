#include "app/protocol/link_frame.hpp"

#include <array>

#include "app/protocol/crc32.hpp"

namespace stridecam::protocol {

std::optional<std::size_t> write_link_frame(std::uint32_t sequence,
                                            std::span<const std::uint8_t> payload,
                                            std::span<std::uint8_t> out) {
  if (payload.size() + kMaxSequenceFieldBytes > kMaxPayloadBytes) return std::nullopt;
  std::array<std::uint8_t, kMaxRawFrameBytes> raw;
  raw[0] = kProtocolVersion;
  raw[1] = static_cast<std::uint8_t>(sequence);
  std::size_t length = kFrameHeaderBytes;
  for (std::uint8_t b : payload)
    raw[length++] = b;
  // Protobuf fields may come in any order: appending Packet.sequence (varint
  // wire type) to an encoded Packet is the encoding of the Packet with it set.
  raw[length++] = static_cast<std::uint8_t>(stridecam_link_Packet_sequence_tag << 3);
  for (std::uint32_t rest = sequence;; rest >>= 7) {
    if (rest < 0x80) {
      raw[length++] = static_cast<std::uint8_t>(rest);
      break;
    }
    raw[length++] = static_cast<std::uint8_t>(0x80 | (rest & 0x7F));
  }
  const std::uint32_t crc = crc32(std::span(raw.data(), length));
  for (int i = 0; i < 4; ++i)
    raw[length++] = static_cast<std::uint8_t>(crc >> (8 * i));

  if (out.empty()) return std::nullopt;
  const auto encoded = cobs_encode(std::span(raw.data(), length), out.first(out.size() - 1));
  if (!encoded) return std::nullopt;
  out[*encoded] = kFrameDelimiter;
  return *encoded + 1;
}

ParsedFrame parse_link_frame(std::span<const std::uint8_t> encoded,
                             std::span<std::uint8_t, kMaxRawFrameBytes> scratch) {
  ParsedFrame frame;
  if (encoded.size() > kMaxEncodedFrameBytes) {
    frame.error = FrameError::kTooLong;
    return frame;
  }
  const auto raw_length = cobs_decode(encoded, scratch);
  if (!raw_length) {
    frame.error = FrameError::kMalformedCobs;
    return frame;
  }
  if (*raw_length < kFrameHeaderBytes + kFrameCrcBytes) {
    frame.error = FrameError::kTooShort;
    return frame;
  }
  const std::size_t covered = *raw_length - kFrameCrcBytes;
  std::uint32_t received_crc = 0;
  for (std::size_t i = 0; i < kFrameCrcBytes; ++i) {
    received_crc |= static_cast<std::uint32_t>(scratch[covered + i]) << (8 * i);
  }
  if (crc32(scratch.first(covered)) != received_crc) {
    frame.error = FrameError::kBadCrc;
    return frame;
  }
  frame.version = scratch[0];
  frame.sequence = scratch[1];
  if (frame.version != kProtocolVersion) {
    frame.error = FrameError::kUnknownVersion;
    return frame;
  }
  frame.payload = scratch.subspan(kFrameHeaderBytes, covered - kFrameHeaderBytes);
  return frame;
}

}  // namespace stridecam::protocol
