// popcount((base | moving) XOR target) over bit-packed rows: the mismatch
// between a silhouette and a body whose fixed segments are drawn in `base`
// and whose moving segments are drawn in `moving`, without first merging the
// two. A NEON vector path and its scalar twin, held equal by a test.
#pragma once

#include <cstddef>
#include <cstdint>

namespace stridecam {

// `words` must be even (whole 128-bit vectors), as BitMaskView rows are.
std::uint64_t union_mismatch_count_scalar(const std::uint64_t* base, const std::uint64_t* moving,
                                          const std::uint64_t* target, std::size_t words);
std::uint64_t union_mismatch_count_neon(const std::uint64_t* base, const std::uint64_t* moving,
                                        const std::uint64_t* target, std::size_t words);

inline std::uint64_t union_mismatch_count(const std::uint64_t* base, const std::uint64_t* moving,
                                          const std::uint64_t* target, std::size_t words) {
  return union_mismatch_count_neon(base, moving, target, words);
}

// The same over a window of `words` words (even) in each of `rows` rows that
// start `row_words` words apart: a moving leg drawn only in those columns.
std::uint64_t union_mismatch_count_window_scalar(const std::uint64_t* base,
                                                 const std::uint64_t* moving,
                                                 const std::uint64_t* target, std::size_t row_words,
                                                 std::size_t rows, std::size_t words);
std::uint64_t union_mismatch_count_window_neon(const std::uint64_t* base,
                                               const std::uint64_t* moving,
                                               const std::uint64_t* target, std::size_t row_words,
                                               std::size_t rows, std::size_t words);

inline std::uint64_t union_mismatch_count_window(const std::uint64_t* base,
                                                 const std::uint64_t* moving,
                                                 const std::uint64_t* target, std::size_t row_words,
                                                 std::size_t rows, std::size_t words) {
  return union_mismatch_count_window_neon(base, moving, target, row_words, rows, words);
}

// popcount(a AND b): the overlap of two drawn legs (a leg latched onto the
// other one overlaps it almost entirely).
std::uint64_t overlap_count_scalar(const std::uint64_t* a, const std::uint64_t* b,
                                   std::size_t words);
std::uint64_t overlap_count_neon(const std::uint64_t* a, const std::uint64_t* b, std::size_t words);

inline std::uint64_t overlap_count(const std::uint64_t* a, const std::uint64_t* b,
                                   std::size_t words) {
  return overlap_count_neon(a, b, words);
}

}  // namespace stridecam
