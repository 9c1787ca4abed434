// The accumulation every bit-mask counting kernel shares: popcount a stream of
// 128-bit vectors and sum the counts without overflow. Byte counts (<= 8 per
// byte) go into u16 lanes; 31 vectors keep each lane below 31 * 2 * 8 = 496
// before widening to u64.
#pragma once

#include <cstddef>
#include <cstdint>

#include "algo/core/neon.hpp"

namespace stridecam {

// vector_at(v) returns the v-th 16-byte vector whose set bits are counted.
template <typename VectorAt>
inline std::uint64_t popcount_vectors_neon(std::size_t vectors, VectorAt vector_at) {
  constexpr std::size_t kVectorsPerBlock = 31;
  uint64x2_t total = vdupq_n_u64(0);
  std::size_t v = 0;
  while (v < vectors) {
    const std::size_t block_end = v + kVectorsPerBlock < vectors ? v + kVectorsPerBlock : vectors;
    uint16x8_t acc = vdupq_n_u16(0);
    for (; v < block_end; ++v)
      acc = vpadalq_u8(acc, vcntq_u8(vector_at(v)));
    total = vpadalq_u32(total, vpaddlq_u16(acc));
  }
  return vgetq_lane_u64(total, 0) + vgetq_lane_u64(total, 1);
}

// The same over a window: `vectors` vectors in each of `rows` rows,
// vector_at(row, v). Whole rows go into a block of at most 255 vectors (u16
// lanes below 255 * 2 * 8 = 4080); a row of more than 255 is a block itself.
template <typename VectorAt>
inline std::uint64_t popcount_window_neon(std::size_t rows, std::size_t vectors,
                                          VectorAt vector_at) {
  constexpr std::size_t kMaxVectorsPerBlock = 255;
  if (vectors > kMaxVectorsPerBlock) {
    std::uint64_t sum = 0;
    for (std::size_t r = 0; r < rows; ++r)
      sum += popcount_vectors_neon(vectors, [&](std::size_t v) { return vector_at(r, v); });
    return sum;
  }
  uint64x2_t total = vdupq_n_u64(0);
  const std::size_t rows_per_block = vectors > 0 ? kMaxVectorsPerBlock / vectors : rows;
  std::size_t r = 0;
  while (r < rows) {
    const std::size_t block_end = r + rows_per_block < rows ? r + rows_per_block : rows;
    uint16x8_t acc = vdupq_n_u16(0);
    for (; r < block_end; ++r) {
      for (std::size_t v = 0; v < vectors; ++v)
        acc = vpadalq_u8(acc, vcntq_u8(vector_at(r, v)));
    }
    total = vpadalq_u32(total, vpaddlq_u16(acc));
  }
  return vgetq_lane_u64(total, 0) + vgetq_lane_u64(total, 1);
}

}  // namespace stridecam
