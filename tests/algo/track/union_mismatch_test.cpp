#include "algo/track/union_mismatch.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

namespace stridecam {
namespace {

TEST(UnionMismatch, NeonEqualsScalarOnRandomInputs) {
  std::mt19937_64 rng(7);
  for (std::size_t words : {2U, 4U, 6U, 62U, 64U, 1080U, 4000U}) {
    std::vector<std::uint64_t> a(words), b(words), c(words);
    for (int trial = 0; trial < 20; ++trial) {
      for (std::size_t i = 0; i < words; ++i) {
        a[i] = rng() & rng();  // sparse and dense mixes
        b[i] = trial % 2 ? rng() : 0;
        c[i] = rng() | (trial % 3 ? 0 : rng());
      }
      EXPECT_EQ(union_mismatch_count_neon(a.data(), b.data(), c.data(), words),
                union_mismatch_count_scalar(a.data(), b.data(), c.data(), words))
          << words;
    }
  }
}

TEST(OverlapCount, NeonEqualsScalarOnRandomInputs) {
  std::mt19937_64 rng(11);
  for (std::size_t words : {2U, 6U, 62U, 64U, 1080U}) {
    std::vector<std::uint64_t> a(words), b(words);
    for (int trial = 0; trial < 20; ++trial) {
      for (std::size_t i = 0; i < words; ++i) {
        a[i] = rng();
        b[i] = trial % 2 ? rng() : ~std::uint64_t{0};
      }
      EXPECT_EQ(overlap_count_neon(a.data(), b.data(), words),
                overlap_count_scalar(a.data(), b.data(), words));
    }
  }
  std::vector<std::uint64_t> a(2, 0b1110), b(2, 0b0111);
  EXPECT_EQ(overlap_count(a.data(), b.data(), 2), 4U);  // bits 1 and 2 in both words
}

TEST(UnionMismatch, CountsTheSymmetricDifferenceOfTheUnion) {
  std::vector<std::uint64_t> base(2, 0), moving(2, 0), target(2, 0);
  base[0] = 0b0011;
  moving[0] = 0b0110;
  target[0] = 0b1100;
  // union 0111 vs target 1100: differ at bits 0, 1, 3.
  EXPECT_EQ(union_mismatch_count(base.data(), moving.data(), target.data(), 2), 3U);
  std::vector<std::uint64_t> full(2, ~std::uint64_t{0});
  EXPECT_EQ(union_mismatch_count(full.data(), base.data(), target.data(), 2), 126U);
}

// Windows of a few rows' words against the scalar twin; the full window is
// the flat count.
TEST(UnionMismatch, WindowNeonEqualsScalarOnRandomMasks) {
  std::mt19937_64 rng(23);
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
      const std::uint64_t scalar = union_mismatch_count_window_scalar(
          a.data() + s.first, b.data() + s.first, c.data() + s.first, s.row_words, s.rows, s.words);
      EXPECT_EQ(union_mismatch_count_window_neon(a.data() + s.first, b.data() + s.first,
                                                 c.data() + s.first, s.row_words, s.rows, s.words),
                scalar)
          << s.row_words << " " << s.rows << " " << s.words;
      if (s.words == s.row_words) {
        EXPECT_EQ(scalar, union_mismatch_count_scalar(a.data(), b.data(), c.data(), n));
      }
    }
  }
}

}  // namespace
}  // namespace stridecam
