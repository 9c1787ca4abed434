#include "algo/image/bit_mask.hpp"

#include "algo/core/check.hpp"

namespace stridecam {

BitMaskView BitMaskView::over(std::span<std::uint64_t> storage, int width, int height) {
  STRIDECAM_CHECK(width > 0 && height > 0);
  STRIDECAM_CHECK(storage.size() >= words_for(width, height));
  return {storage.data(), width, height, words_per_row_for(width)};
}

void pack_mask(ConstGrayView bytes, const BitMaskView& bits) {
  STRIDECAM_CHECK(bytes.same_size(bits.width, bits.height));
  for (int y = 0; y < bits.height; ++y) {
    const std::uint8_t* src = bytes.row(y);
    std::uint64_t* dst = bits.row(y);
    for (int w = 0; w < bits.words_per_row; ++w) {
      std::uint64_t word = 0;
      const int x0 = w * 64;
      const int n = bits.width - x0 < 64 ? bits.width - x0 : 64;
      for (int i = 0; i < n; ++i)
        word |= static_cast<std::uint64_t>(src[x0 + i] != 0) << i;
      dst[w] = word;
    }
  }
}

}  // namespace stridecam
