// Byte <-> bit mask conversion:
// NEON paths with scalar twins that tests hold equal.
#pragma once

#include <cstdint>

namespace stridecam {

// One row: bytes (0 = off, anything else = on) to bits, `words` 64-bit words
// (>= ceil(width / 64)); bits past `width` are written as 0. The scalar twin is
// pack_mask() in algo/image/bit_mask.hpp, row by row.
void pack_mask_row_neon(const std::uint8_t* bytes, int width, std::uint64_t* words, int word_count);

// One row: bits to bytes, 0xFF for a set bit and 0 for a clear one.
void unpack_mask_row_scalar(const std::uint64_t* words, int width, std::uint8_t* bytes);
void unpack_mask_row_neon(const std::uint64_t* words, int width, std::uint8_t* bytes);

}  // namespace stridecam
