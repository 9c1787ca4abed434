// Consistent Overhead Byte Stuffing (Cheshire & Baker, 1999): removes every
// 0x00 from a frame so 0x00 can delimit frames. Overhead is one byte per 254
// bytes, plus one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace stridecam::protocol {

constexpr std::size_t cobs_max_encoded_size(std::size_t raw_bytes) {
  return raw_bytes + raw_bytes / 254 + 1;
}

// Encodes `raw` into `out` (no delimiter). Returns the encoded length, or
// nullopt when `out` is too small.
std::optional<std::size_t> cobs_encode(std::span<const std::uint8_t> raw,
                                       std::span<std::uint8_t> out);

// Decodes one COBS block (no delimiter, no 0x00 inside) into `out`. Returns the
// decoded length, or nullopt when the block is malformed or `out` is too small.
std::optional<std::size_t> cobs_decode(std::span<const std::uint8_t> encoded,
                                       std::span<std::uint8_t> out);

}  // namespace stridecam::protocol
