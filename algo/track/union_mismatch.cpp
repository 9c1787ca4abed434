#include "algo/track/union_mismatch.hpp"

#include <bit>

#include "algo/core/check.hpp"
#include "algo/core/neon.hpp"

namespace stridecam {

std::uint64_t union_mismatch_count_scalar(const std::uint64_t* base, const std::uint64_t* moving,
                                          const std::uint64_t* target, std::size_t words) {
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < words; ++i) {
    count += static_cast<std::uint64_t>(std::popcount((base[i] | moving[i]) ^ target[i]));
  }
  return count;
}

std::uint64_t union_mismatch_count_neon(const std::uint64_t* base, const std::uint64_t* moving,
                                        const std::uint64_t* target, std::size_t words) {
  STRIDECAM_CHECK(words % 2 == 0);
  const auto* pb = reinterpret_cast<const std::uint8_t*>(base);
  const auto* pm = reinterpret_cast<const std::uint8_t*>(moving);
  const auto* pt = reinterpret_cast<const std::uint8_t*>(target);
  const std::size_t vectors = words / 2;
  uint64x2_t total = vdupq_n_u64(0);
  std::size_t v = 0;
  // As mismatch_count_neon: 31 vectors per u16 block stay far from overflow.
  while (v < vectors) {
    const std::size_t block_end = v + 31 < vectors ? v + 31 : vectors;
    uint16x8_t acc = vdupq_n_u16(0);
    for (; v < block_end; ++v) {
      const uint8x16_t body = vorrq_u8(vld1q_u8(pb + 16 * v), vld1q_u8(pm + 16 * v));
      acc = vpadalq_u8(acc, vcntq_u8(veorq_u8(body, vld1q_u8(pt + 16 * v))));
    }
    total = vpadalq_u32(total, vpaddlq_u16(acc));
  }
  return vgetq_lane_u64(total, 0) + vgetq_lane_u64(total, 1);
}

std::uint64_t overlap_count_scalar(const std::uint64_t* a, const std::uint64_t* b,
                                   std::size_t words) {
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < words; ++i)
    count += static_cast<std::uint64_t>(std::popcount(a[i] & b[i]));
  return count;
}

std::uint64_t overlap_count_neon(const std::uint64_t* a, const std::uint64_t* b,
                                 std::size_t words) {
  STRIDECAM_CHECK(words % 2 == 0);
  const auto* pa = reinterpret_cast<const std::uint8_t*>(a);
  const auto* pb = reinterpret_cast<const std::uint8_t*>(b);
  const std::size_t vectors = words / 2;
  uint64x2_t total = vdupq_n_u64(0);
  std::size_t v = 0;
  while (v < vectors) {
    const std::size_t block_end = v + 31 < vectors ? v + 31 : vectors;
    uint16x8_t acc = vdupq_n_u16(0);
    for (; v < block_end; ++v) {
      acc = vpadalq_u8(acc, vcntq_u8(vandq_u8(vld1q_u8(pa + 16 * v), vld1q_u8(pb + 16 * v))));
    }
    total = vpadalq_u32(total, vpaddlq_u16(acc));
  }
  return vgetq_lane_u64(total, 0) + vgetq_lane_u64(total, 1);
}

}  // namespace stridecam
