// Packet <-> protobuf bytes through nanopb, into caller-provided buffers (no
// allocation), plus the semantic checks a decoded packet must pass before a
// reader believes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

constexpr std::size_t kSegmentCount = 8;
constexpr std::int32_t kMaxAbsAngleCdeg = 18000;
constexpr std::size_t kMaxBatchEntries = 8;
constexpr std::uint8_t kMaxFitPercent = 100;
// device_id and firmware_version: at most 24 bytes of UTF-8 (nanopb's
// max_size counts the terminating NUL).
constexpr std::size_t kMaxWireStringBytes = 24;
static_assert(sizeof(stridecam_link_SessionStart{}.device_id) == kMaxWireStringBytes + 1);
static_assert(sizeof(stridecam_link_SessionStart{}.firmware_version) == kMaxWireStringBytes + 1);

// Well-formed UTF-8 (no overlong forms, surrogates or code points past
// U+10FFFF): what a proto3 string must hold.
bool is_utf8(std::string_view text);

// Copies `text` into a SessionStart string field (kMaxWireStringBytes + 1
// bytes), so the packet always decodes: a longer text is cut after its last
// whole character that fits, a text that is not UTF-8 leaves the field empty.
// False when it did either.
bool set_wire_string(char (&field)[kMaxWireStringBytes + 1], std::string_view text);

// Returns the encoded length, or nullopt when `out` is too small.
std::optional<std::size_t> encode_packet(const stridecam_link_Packet& packet,
                                         std::span<std::uint8_t> out);

// Encoded length without writing anything.
std::size_t encoded_packet_size(const stridecam_link_Packet& packet);

// False when the bytes are not a Packet or the Packet breaks the protocol's
// rules (see is_well_formed).
bool decode_packet(std::span<const std::uint8_t> payload, stridecam_link_Packet& out);

// The rules the .proto comments state: angle counts match validity, batch
// fields agree, enums are known, angles are within (-180, 180] degrees, a
// fit (absent, or one per valid frame) within 0..100, strings are UTF-8.
bool is_well_formed(const stridecam_link_Packet& packet);

}  // namespace stridecam::protocol
