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

}  // namespace stridecam
