// One link frame on the wire (the byte layout readers rely on, see README.md):
//
//   COBS( version:u8 | sequence:u8 | payload | crc32:u32 little-endian ) 0x00
//
// payload is one protobuf-encoded stridecam.link.Packet; the CRC-32 covers
// version, sequence and payload. The header holds the sequence number's low 8
// bits; write_link_frame appends the full number to the payload as Packet
// field 15 (`sequence`), so a reader counts any gap exactly. 0x00 appears only as the delimiter, so
// a reader joining mid-stream starts at the next 0x00.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "app/protocol/cobs.hpp"
#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

constexpr std::uint8_t kProtocolVersion = stridecam_link_ProtocolVersion_PROTOCOL_VERSION_CURRENT;
constexpr std::uint8_t kFrameDelimiter = 0x00;
constexpr std::size_t kFrameHeaderBytes = 2;  // version, sequence
constexpr std::size_t kFrameCrcBytes = 4;
constexpr std::size_t kMaxPayloadBytes = stridecam_link_Packet_size;
constexpr std::size_t kMaxRawFrameBytes = kFrameHeaderBytes + kMaxPayloadBytes + kFrameCrcBytes;
constexpr std::size_t kMaxEncodedFrameBytes = cobs_max_encoded_size(kMaxRawFrameBytes);
// Packet.sequence as write_link_frame appends it: tag byte + varint of 1-5 bytes.
constexpr std::size_t kMaxSequenceFieldBytes = 6;
constexpr std::size_t kMaxWireFrameBytes = kMaxEncodedFrameBytes + 1;  // + delimiter

// Writes the wire frame (with its trailing delimiter) into `out`: `payload`
// (a Packet without its sequence field) followed by Packet.sequence =
// `sequence`. Returns its length, or nullopt when the payload is too long or
// `out` too small.
std::optional<std::size_t> write_link_frame(std::uint32_t sequence,
                                            std::span<const std::uint8_t> payload,
                                            std::span<std::uint8_t> out);

enum class FrameError : std::uint8_t {
  kNone = 0,
  kMalformedCobs,
  kTooShort,
  kTooLong,
  kBadCrc,
  kUnknownVersion,
};

struct ParsedFrame {
  FrameError error = FrameError::kNone;
  std::uint8_t version = 0;
  std::uint8_t sequence = 0;  // the header's low 8 bits; the full number is in the Packet
  std::span<const std::uint8_t> payload;  // points into the caller's scratch
};

// Parses one COBS block (the bytes between two delimiters). `scratch` must
// hold kMaxRawFrameBytes; the payload of the result lives there.
ParsedFrame parse_link_frame(std::span<const std::uint8_t> encoded,
                             std::span<std::uint8_t, kMaxRawFrameBytes> scratch);

}  // namespace stridecam::protocol
