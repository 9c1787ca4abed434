#include "algo/track/union_mismatch.hpp"

#include <bit>

#include "algo/core/check.hpp"
#include "algo/core/neon.hpp"
#include "algo/image/popcount_blocks.hpp"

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
  return popcount_vectors_neon(words / 2, [&](std::size_t v) {
    const uint8x16_t body = vorrq_u8(vld1q_u8(pb + 16 * v), vld1q_u8(pm + 16 * v));
    return veorq_u8(body, vld1q_u8(pt + 16 * v));
  });
}

std::uint64_t union_mismatch_count_window_scalar(const std::uint64_t* base,
                                                 const std::uint64_t* moving,
                                                 const std::uint64_t* target, std::size_t row_words,
                                                 std::size_t rows, std::size_t words) {
  std::uint64_t count = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t at = r * row_words;
    count += union_mismatch_count_scalar(base + at, moving + at, target + at, words);
  }
  return count;
}

std::uint64_t union_mismatch_count_window_neon(const std::uint64_t* base,
                                               const std::uint64_t* moving,
                                               const std::uint64_t* target, std::size_t row_words,
                                               std::size_t rows, std::size_t words) {
  STRIDECAM_CHECK(words % 2 == 0 && row_words % 2 == 0);
  const auto* pb = reinterpret_cast<const std::uint8_t*>(base);
  const auto* pm = reinterpret_cast<const std::uint8_t*>(moving);
  const auto* pt = reinterpret_cast<const std::uint8_t*>(target);
  const std::size_t row_bytes = 8 * row_words;
  return popcount_window_neon(rows, words / 2, [&](std::size_t r, std::size_t v) {
    const std::size_t at = r * row_bytes + 16 * v;
    const uint8x16_t body = vorrq_u8(vld1q_u8(pb + at), vld1q_u8(pm + at));
    return veorq_u8(body, vld1q_u8(pt + at));
  });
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
  return popcount_vectors_neon(words / 2, [&](std::size_t v) {
    return vandq_u8(vld1q_u8(pa + 16 * v), vld1q_u8(pb + 16 * v));
  });
}

}  // namespace stridecam
