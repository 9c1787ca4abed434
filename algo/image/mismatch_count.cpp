#include "algo/image/mismatch_count.hpp"

#include <bit>

#include "algo/core/check.hpp"
#include "algo/core/neon.hpp"

namespace stridecam {

std::uint64_t mismatch_count_scalar(const std::uint64_t* a, const std::uint64_t* b,
                                    std::size_t words) {
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < words; ++i)
    count += static_cast<std::uint64_t>(std::popcount(a[i] ^ b[i]));
  return count;
}

std::uint64_t mismatch_count_neon(const std::uint64_t* a, const std::uint64_t* b,
                                  std::size_t words) {
  STRIDECAM_CHECK(words % 2 == 0);
  const auto* pa = reinterpret_cast<const std::uint8_t*>(a);
  const auto* pb = reinterpret_cast<const std::uint8_t*>(b);
  const std::size_t vectors = words / 2;
  uint64x2_t total = vdupq_n_u64(0);
  std::size_t v = 0;
  // Byte counts (<= 8 each) summed into u16 lanes: 31 vectors of 16 bytes keep
  // each u16 lane below 31 * 2 * 8 = 496, far from overflow, before widening.
  while (v < vectors) {
    const std::size_t block_end = v + 31 < vectors ? v + 31 : vectors;
    uint16x8_t acc = vdupq_n_u16(0);
    for (; v < block_end; ++v) {
      const uint8x16_t diff = veorq_u8(vld1q_u8(pa + 16 * v), vld1q_u8(pb + 16 * v));
      acc = vpadalq_u8(acc, vcntq_u8(diff));
    }
    total = vpadalq_u32(total, vpaddlq_u16(acc));
  }
  return vgetq_lane_u64(total, 0) + vgetq_lane_u64(total, 1);
}

}  // namespace stridecam
