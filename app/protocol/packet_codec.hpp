// Packet <-> protobuf bytes through nanopb, into caller-provided buffers (no
// allocation), plus the semantic checks a decoded packet must pass before a
// reader believes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

constexpr std::size_t kSegmentCount = 8;
constexpr std::int32_t kMaxAbsAngleCdeg = 18000;
constexpr std::size_t kMaxBatchEntries = 8;

// Returns the encoded length, or nullopt when `out` is too small.
std::optional<std::size_t> encode_packet(const stridecam_link_Packet& packet,
                                         std::span<std::uint8_t> out);

// Encoded length without writing anything.
std::size_t encoded_packet_size(const stridecam_link_Packet& packet);

// False when the bytes are not a Packet or the Packet breaks the protocol's
// rules (see is_well_formed).
bool decode_packet(std::span<const std::uint8_t> payload, stridecam_link_Packet& out);

// The rules the .proto comments state: angle counts match validity, batch
// fields agree, enums are known, angles are within (-180, 180] degrees.
bool is_well_formed(const stridecam_link_Packet& packet);

}  // namespace stridecam::protocol
