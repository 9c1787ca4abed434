// Byte <-> bit mask conversion and the Sobel edge map:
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

// Sobel magnitude min(255, |gx| + |gy|) of row y from rows y-1, y, y+1; the
// first and last columns are 0 (no neighbours on one side).
void sobel_row_scalar(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below,
                      int width, std::uint8_t* out);
void sobel_row_neon(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below,
                    int width, std::uint8_t* out);

// out = a AND b, bytewise (edge map = Sobel response inside the silhouette).
void and_bytes_scalar(const std::uint8_t* a, const std::uint8_t* b, int count, std::uint8_t* out);
void and_bytes_neon(const std::uint8_t* a, const std::uint8_t* b, int count, std::uint8_t* out);

}  // namespace stridecam
