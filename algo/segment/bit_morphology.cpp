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

}  // namespace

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
