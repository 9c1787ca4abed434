// A binary image packed one bit per pixel, rows padded to whole 128-bit
// vectors so a NEON kernel can run a row without a scalar tail. The owner
// provides storage sized with words_for(); the mask never allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "algo/core/image_view.hpp"

namespace stridecam {

struct BitMaskView {
  std::uint64_t* words = nullptr;
  int width = 0;
  int height = 0;
  int words_per_row = 0;  // always even: whole 128-bit vectors

  static constexpr int words_per_row_for(int width) { return ((width + 127) / 128) * 2; }
  static constexpr std::size_t words_for(int width, int height) {
    return static_cast<std::size_t>(words_per_row_for(width)) * static_cast<std::size_t>(height);
  }
  static BitMaskView over(std::span<std::uint64_t> storage, int width, int height);

  std::size_t word_count() const {
    return static_cast<std::size_t>(words_per_row) * static_cast<std::size_t>(height);
  }
  std::uint64_t* row(int y) const { return words + static_cast<std::ptrdiff_t>(y) * words_per_row; }
  bool get(int x, int y) const { return (row(y)[x >> 6] >> (x & 63)) & 1U; }
  void set(int x, int y, bool on) const {
    const std::uint64_t bit = std::uint64_t{1} << (x & 63);
    std::uint64_t& w = row(y)[x >> 6];
    w = on ? (w | bit) : (w & ~bit);
  }
};

// Packs a byte mask (0 = off, anything else = on) into bits; padding bits are 0.
void pack_mask(ConstGrayView bytes, const BitMaskView& bits);

}  // namespace stridecam
