#include "algo/image/mismatch_count.hpp"

#include <bit>

#include "algo/core/check.hpp"
#include "algo/core/neon.hpp"
#include "algo/image/popcount_blocks.hpp"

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
  return popcount_vectors_neon(words / 2, [&](std::size_t v) {
    return veorq_u8(vld1q_u8(pa + 16 * v), vld1q_u8(pb + 16 * v));
  });
}

std::uint64_t mismatch_count_window_scalar(const std::uint64_t* a, const std::uint64_t* b,
                                           std::size_t row_words, std::size_t rows,
                                           std::size_t words) {
  std::uint64_t count = 0;
  for (std::size_t r = 0; r < rows; ++r)
    count += mismatch_count_scalar(a + r * row_words, b + r * row_words, words);
  return count;
}

std::uint64_t mismatch_count_window_neon(const std::uint64_t* a, const std::uint64_t* b,
                                         std::size_t row_words, std::size_t rows,
                                         std::size_t words) {
  STRIDECAM_CHECK(words % 2 == 0 && row_words % 2 == 0);
  const auto* pa = reinterpret_cast<const std::uint8_t*>(a);
  const auto* pb = reinterpret_cast<const std::uint8_t*>(b);
  const std::size_t row_bytes = 8 * row_words;
  return popcount_window_neon(rows, words / 2, [&](std::size_t r, std::size_t v) {
    const std::size_t at = r * row_bytes + 16 * v;
    return veorq_u8(vld1q_u8(pa + at), vld1q_u8(pb + at));
  });
}

}  // namespace stridecam
