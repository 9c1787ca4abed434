// CRC-32 as in zlib, Ethernet and PNG (reflected polynomial 0xEDB88320,
// initial value and final xor 0xFFFFFFFF): every platform a reader may be
// written on has it (Python zlib.crc32, a ten-line JavaScript loop).
#pragma once

#include <cstdint>
#include <span>

namespace stridecam::protocol {

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace stridecam::protocol
