#include "algo/image/bit_mask.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "algo/image/mismatch_count.hpp"

namespace stridecam {
namespace {

TEST(BitMask, RowsArePaddedToWholeVectors) {
  EXPECT_EQ(BitMaskView::words_per_row_for(1), 2);
  EXPECT_EQ(BitMaskView::words_per_row_for(128), 2);
  EXPECT_EQ(BitMaskView::words_per_row_for(129), 4);
  EXPECT_EQ(BitMaskView::words_per_row_for(320), 6);
}

TEST(BitMask, PackKeepsEveryPixelAndZeroesThePadding) {
  const int w = 150, h = 7;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w * h));
  for (int i = 0; i < w * h; ++i)
    bytes[static_cast<std::size_t>(i)] = (i * 7 % 5 == 0) ? 255 : 0;
  std::vector<std::uint64_t> storage(BitMaskView::words_for(w, h), ~0ULL);
  const BitMaskView bits = BitMaskView::over(storage, w, h);
  pack_mask({bytes.data(), w, h, w}, bits);
  int on = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ASSERT_EQ(bits.get(x, y), bytes[static_cast<std::size_t>(y * w + x)] != 0);
      on += bits.get(x, y);
    }
  std::vector<std::uint64_t> zero(storage.size(), 0);
  EXPECT_EQ(mismatch_count(storage.data(), zero.data(), storage.size()),
            static_cast<std::uint64_t>(on));
}

}  // namespace
}  // namespace stridecam
