#include "algo/image/mismatch_count.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "algo/core/neon.hpp"

namespace stridecam {
namespace {

TEST(MismatchCount, RunsTheInstructionSetThisBuildTargets) {
#if defined(__aarch64__)
  EXPECT_EQ(STRIDECAM_NATIVE_NEON, 1) << "arm64 builds must use native NEON";
#else
  EXPECT_EQ(STRIDECAM_NATIVE_NEON, 0) << "x86 builds go through SIMDe";
#endif
}

TEST(MismatchCount, IdenticalMasksDifferNowhere) {
  std::vector<std::uint64_t> a(64, 0xDEADBEEFCAFEF00DULL);
  EXPECT_EQ(mismatch_count_neon(a.data(), a.data(), a.size()), 0U);
  EXPECT_EQ(mismatch_count_scalar(a.data(), a.data(), a.size()), 0U);
}

TEST(MismatchCount, ComplementaryMasksDifferEverywhere) {
  std::vector<std::uint64_t> a(40, 0), b(40, ~0ULL);
  EXPECT_EQ(mismatch_count_neon(a.data(), b.data(), a.size()), 40U * 64U);
}

TEST(MismatchCount, VectorPathEqualsScalarTwinOnRandomMasks) {
  std::mt19937_64 rng(12345);
  // Lengths around the kernel's 31-vector accumulation blocks and beyond.
  for (std::size_t words : {2U, 4U, 30U, 60U, 62U, 64U, 124U, 600U, 2402U}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<std::uint64_t> a(words), b(words);
      for (auto& w : a)
        w = rng();
      for (auto& w : b)
        w = trial % 2 ? rng() : ~0ULL;  // dense and random differences
      ASSERT_EQ(mismatch_count_neon(a.data(), b.data(), words),
                mismatch_count_scalar(a.data(), b.data(), words))
          << "words=" << words << " trial=" << trial;
    }
  }
}

TEST(MismatchCount, ScalarTwinCountsBits) {
  std::vector<std::uint64_t> a = {0b1011, 0}, b = {0b0001, 1ULL << 63};
  EXPECT_EQ(mismatch_count_scalar(a.data(), b.data(), 2), 3U);
}

// Windows of a few rows' words against the scalar twin; the full window is
// the flat count.
TEST(MismatchCount, WindowNeonEqualsScalarOnRandomMasks) {
  std::mt19937_64 rng(99);
  struct Shape {
    std::size_t row_words, rows, first, words;
  };
  for (const Shape& s :
       {Shape{2, 1, 0, 2}, Shape{6, 37, 2, 2}, Shape{6, 180, 0, 4}, Shape{6, 180, 0, 6},
        Shape{8, 300, 4, 4}, Shape{64, 9, 10, 40}, Shape{600, 3, 2, 520}, Shape{6, 5, 2, 0}}) {
    const std::size_t n = s.row_words * s.rows;
    std::vector<std::uint64_t> a(n), b(n), c(n);
    for (int trial = 0; trial < 10; ++trial) {
      for (std::size_t i = 0; i < n; ++i) {
        a[i] = rng() & rng();
        b[i] = trial % 2 ? rng() : 0;
        c[i] = trial % 3 ? rng() : ~std::uint64_t{0};
      }
      const std::uint64_t scalar = mismatch_count_window_scalar(
          a.data() + s.first, c.data() + s.first, s.row_words, s.rows, s.words);
      EXPECT_EQ(mismatch_count_window_neon(a.data() + s.first, c.data() + s.first, s.row_words,
                                           s.rows, s.words),
                scalar)
          << s.row_words << " " << s.rows << " " << s.words;
      if (s.words == s.row_words) {
        EXPECT_EQ(scalar, mismatch_count_scalar(a.data(), c.data(), n));
      }
    }
  }
}

}  // namespace
}  // namespace stridecam
