// Counts the pixels where two bit-packed masks differ: popcount(a XOR b), the
// heart of a silhouette mismatch cost. A NEON vector path and its scalar twin;
// tests hold them equal on random inputs (x86 through SIMDe, arm64 natively).
#pragma once

#include <cstddef>
#include <cstdint>

namespace stridecam {

// `words` must be even (whole 128-bit vectors), as BitMaskView rows are.
std::uint64_t mismatch_count_scalar(const std::uint64_t* a, const std::uint64_t* b,
                                    std::size_t words);
std::uint64_t mismatch_count_neon(const std::uint64_t* a, const std::uint64_t* b,
                                  std::size_t words);

inline std::uint64_t mismatch_count(const std::uint64_t* a, const std::uint64_t* b,
                                    std::size_t words) {
  return mismatch_count_neon(a, b, words);
}

// The same over a window of `words` words (even) in each of `rows` rows that
// start `row_words` words apart (a BitMaskView's words_per_row): the count
// where only those columns can differ.
std::uint64_t mismatch_count_window_scalar(const std::uint64_t* a, const std::uint64_t* b,
                                           std::size_t row_words, std::size_t rows,
                                           std::size_t words);
std::uint64_t mismatch_count_window_neon(const std::uint64_t* a, const std::uint64_t* b,
                                         std::size_t row_words, std::size_t rows,
                                         std::size_t words);

inline std::uint64_t mismatch_count_window(const std::uint64_t* a, const std::uint64_t* b,
                                           std::size_t row_words, std::size_t rows,
                                           std::size_t words) {
  return mismatch_count_window_neon(a, b, row_words, rows, words);
}

}  // namespace stridecam
