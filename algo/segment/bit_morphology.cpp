#include "algo/segment/bit_morphology.hpp"

#include <algorithm>
#include <cstdint>

#include "algo/core/check.hpp"

namespace stridecam {
namespace {

std::uint64_t valid_bits(int width, int word) {
  const int first = word * 64;
  if (first + 64 <= width) return ~std::uint64_t{0};
  if (first >= width) return 0;
  return (std::uint64_t{1} << (width - first)) - 1;
}

// Each pixel ORed / ANDed with its left and right neighbours, in place.
template <bool kDilate>
void horizontal_pass(const BitMaskView& m) {
  const int words = m.words_per_row;
  for (int y = 0; y < m.height; ++y) {
    std::uint64_t* row = m.row(y);
    std::uint64_t prev = 0;
    for (int i = 0; i < words; ++i) {
      const std::uint64_t w = row[i];
      const std::uint64_t next = i + 1 < words ? row[i + 1] : 0;
      const std::uint64_t left = (w << 1) | (prev >> 63);   // bit x holds pixel x-1
      const std::uint64_t right = (w >> 1) | (next << 63);  // bit x holds pixel x+1
      prev = w;
      row[i] = (kDilate ? (w | left | right) : (w & left & right)) & valid_bits(m.width, i);
    }
  }
}

// Each pixel ORed / ANDed with the pixels above and below, in place; two
// rows of `scratch` keep the original rows the next row still needs.
template <bool kDilate>
void vertical_pass(const BitMaskView& m, const BitMaskView& scratch) {
  const int words = m.words_per_row;
  std::uint64_t* above = scratch.row(0);
  std::uint64_t* current = scratch.row(std::min(1, scratch.height - 1));
  STRIDECAM_CHECK(scratch.height >= 2);
  std::fill(above, above + words, 0U);
  for (int y = 0; y < m.height; ++y) {
    std::uint64_t* row = m.row(y);
    const std::uint64_t* below = y + 1 < m.height ? m.row(y + 1) : nullptr;
    std::copy(row, row + words, current);
    for (int i = 0; i < words; ++i) {
      const std::uint64_t b = below ? below[i] : 0;
      row[i] = kDilate ? (above[i] | row[i] | b) : (above[i] & row[i] & b);
    }
    std::swap(above, current);
  }
}

template <bool kDilate>
void morph_square(const BitMaskView& mask, const BitMaskView& scratch, int radius_px) {
  STRIDECAM_CHECK(mask.width == scratch.width && mask.height == scratch.height);
  for (int r = 0; r < radius_px; ++r)
    horizontal_pass<kDilate>(mask);
  for (int r = 0; r < radius_px; ++r)
    vertical_pass<kDilate>(mask, scratch);
}

// Rows of up to 4096 pixels (BackgroundModel's limit), so per-row state fits the stack.
constexpr int kMaxWordsPerRow = BitMaskView::words_per_row_for(4096);

// Bit-sliced horizontal 3-sum of one row's word i: lo + 2 * hi per pixel.
struct TwoBit {
  std::uint64_t lo, hi;
};
inline TwoBit row_sum3(const std::uint64_t* row, int i, int words) {
  const std::uint64_t w = row[i];
  const std::uint64_t prev = i > 0 ? row[i - 1] : 0, next = i + 1 < words ? row[i + 1] : 0;
  const std::uint64_t left = (w << 1) | (prev >> 63), right = (w >> 1) | (next << 63);
  return {w ^ left ^ right, (w & left) | (w & right) | (left & right)};
}

}  // namespace

void count_filter_3x3(const BitMaskView& src, const BitMaskView& dst, int min_count) {
  STRIDECAM_CHECK(src.width == dst.width && src.height == dst.height && src.words != dst.words);
  const int words = src.words_per_row;
  STRIDECAM_CHECK(words <= kMaxWordsPerRow);
  const int t = std::clamp(min_count, 0, 15);
  // Bit k of t as a word of all ones or all zeros.
  std::uint64_t t_bits[4];
  for (int k = 0; k < 4; ++k)
    t_bits[k] = ((t >> k) & 1) ? ~std::uint64_t{0} : 0;
  std::uint64_t any[kMaxWordsPerRow + 2] = {};  // OR of the three rows, one word of margin
  for (int y = 0; y < src.height; ++y) {
    const std::uint64_t* above = y > 0 ? src.row(y - 1) : nullptr;
    const std::uint64_t* row = src.row(y);
    const std::uint64_t* below = y + 1 < src.height ? src.row(y + 1) : nullptr;
    std::uint64_t* out = dst.row(y);
    for (int i = 0; i < words; ++i)
      any[i + 1] = (above ? above[i] : 0) | row[i] | (below ? below[i] : 0);
    for (int i = 0; i < words; ++i) {
      // Nothing set within reach: the count is 0 (most of a frame).
      if (t > 0 && (any[i + 1] | (any[i] >> 63) | (any[i + 2] << 63)) == 0) {
        out[i] = 0;
        continue;
      }
      const TwoBit a = above ? row_sum3(above, i, words) : TwoBit{0, 0};
      const TwoBit b = row_sum3(row, i, words);
      const TwoBit c = below ? row_sum3(below, i, words) : TwoBit{0, 0};
      // Sum of the three 2-bit numbers as bits x0..x3 (weights 1, 2, 4, 8).
      const std::uint64_t x0 = a.lo ^ b.lo ^ c.lo;
      const std::uint64_t carry = (a.lo & b.lo) | (a.lo & c.lo) | (b.lo & c.lo);
      const std::uint64_t h = a.hi ^ b.hi ^ c.hi;
      const std::uint64_t k1 = (a.hi & b.hi) | (a.hi & c.hi) | (b.hi & c.hi);
      const std::uint64_t x1 = h ^ carry, k2 = h & carry;
      const std::uint64_t x2 = k1 ^ k2, x3 = k1 & k2;
      // x >= t, from the lowest bit up: where t has a 1 the bit must be set,
      // where it has a 0 a set bit is enough.
      const std::uint64_t bits[4] = {x0, x1, x2, x3};
      std::uint64_t ge = ~std::uint64_t{0};
      for (int k = 0; k < 4; ++k)
        ge = (bits[k] & ge) | (~t_bits[k] & (bits[k] | ge));
      out[i] = ge & valid_bits(src.width, i);
    }
  }
}

void dilate_square(const BitMaskView& mask, const BitMaskView& scratch, int radius_px) {
  morph_square<true>(mask, scratch, radius_px);
}
void erode_square(const BitMaskView& mask, const BitMaskView& scratch, int radius_px) {
  morph_square<false>(mask, scratch, radius_px);
}

void copy_bits(const BitMaskView& src, const BitMaskView& dst) {
  STRIDECAM_CHECK(src.word_count() == dst.word_count());
  std::copy(src.words, src.words + src.word_count(), dst.words);
}

}  // namespace stridecam
