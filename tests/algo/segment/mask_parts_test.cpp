// Morphology, blob labelling, distance transform and the downsampler on
// small hand-made masks whose answers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "algo/segment/bit_morphology.hpp"
#include "algo/segment/blob_labeller.hpp"
#include "algo/segment/luma_downsampler.hpp"

namespace stridecam {
namespace {

struct Mask {
  Mask(int w, int h)
      : storage(BitMaskView::words_for(w, h), 0), view(BitMaskView::over(storage, w, h)) {}
  void rect(int x0, int y0, int x1, int y1, bool on = true) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        view.set(x, y, on);
  }
  int count() const {
    int n = 0;
    for (int y = 0; y < view.height; ++y)
      for (int x = 0; x < view.width; ++x)
        n += view.get(x, y);
    return n;
  }
  std::vector<std::uint64_t> storage;
  BitMaskView view;
};

TEST(BitMorphology, DilateAndErodeASquareAcrossWordBoundaries) {
  Mask m(150, 20), scratch(150, 20);
  m.rect(60, 5, 70, 15);  // straddles the 64-bit word boundary
  dilate_square(m.view, scratch.view, 1);
  EXPECT_EQ(m.count(), 12 * 12);
  EXPECT_TRUE(m.view.get(59, 4));
  EXPECT_FALSE(m.view.get(58, 4));
  erode_square(m.view, scratch.view, 2);
  EXPECT_EQ(m.count(), 8 * 8);
  EXPECT_TRUE(m.view.get(61, 6));
  EXPECT_FALSE(m.view.get(60, 6));
}

TEST(BitMorphology, RadiusTwoIsAFiveByFiveSquare) {
  Mask m(200, 30), scratch(200, 30);
  m.rect(127, 12, 128, 13);  // one pixel, last bit of a word
  dilate_square(m.view, scratch.view, 2);
  EXPECT_EQ(m.count(), 25);
  EXPECT_TRUE(m.view.get(125, 10));
  EXPECT_TRUE(m.view.get(129, 14));
  EXPECT_FALSE(m.view.get(130, 12));
}

TEST(BitMorphology, OpeningRemovesSpecksAndKeepsBodies) {
  Mask m(100, 40), scratch(100, 40);
  m.rect(10, 10, 30, 30);
  m.rect(50, 20, 51, 21);  // one noisy pixel
  erode_square(m.view, scratch.view, 1);
  dilate_square(m.view, scratch.view, 1);
  EXPECT_EQ(m.count(), 400);
  EXPECT_FALSE(m.view.get(50, 20));
}

TEST(BitMorphology, CountFilterMatchesACountOfTheNeighbourhood) {
  std::mt19937 rng(5);
  for (const int width : {7, 64, 130, 320}) {
    Mask src(width, 9), dst(width, 9);
    for (int y = 0; y < 9; ++y)
      for (int x = 0; x < width; ++x)
        src.view.set(x, y, rng() % 100 < 55);
    for (int min_count = 0; min_count <= 10; ++min_count) {
      count_filter_3x3(src.view, dst.view, min_count);
      for (int y = 0; y < 9; ++y)
        for (int x = 0; x < width; ++x) {
          int n = 0;  // pixels outside the mask count as clear
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int u = x + dx, v = y + dy;
              n += u >= 0 && u < width && v >= 0 && v < 9 && src.view.get(u, v);
            }
          ASSERT_EQ(dst.view.get(x, y), n >= min_count)
              << "x=" << x << " y=" << y << " width=" << width << " min_count=" << min_count;
        }
      for (int w = 0; w < dst.view.words_per_row; ++w) {  // padding stays clear
        const int valid = std::clamp(width - w * 64, 0, 64);
        if (valid < 64) {
          ASSERT_EQ(valid == 0 ? dst.view.row(0)[w] : dst.view.row(0)[w] >> valid, 0U);
        }
      }
    }
  }
}

TEST(BitMorphology, MajorityRemovesSpecksFillsGapsAndKeepsEdges) {
  Mask m(100, 40), out(100, 40);
  m.rect(10, 10, 30, 30);
  m.rect(20, 20, 21, 21, false);  // a one-pixel gap
  m.rect(50, 20, 51, 21);         // one noisy pixel
  count_filter_3x3(m.view, out.view, 5);
  EXPECT_TRUE(out.view.get(20, 20));
  EXPECT_FALSE(out.view.get(50, 20));
  EXPECT_TRUE(out.view.get(10, 15));   // straight edges stay
  EXPECT_FALSE(out.view.get(10, 10));  // corners round off
  EXPECT_EQ(out.count(), 400 - 4);
}

TEST(BlobLabeller, SeparatesBlobsAndJoinsDiagonals) {
  Mask m(130, 30);
  m.rect(0, 0, 5, 5);        // 25, touches the edge
  m.rect(5, 5, 7, 7);        // diagonal neighbour of the first: same blob (8-connected)
  m.rect(100, 10, 130, 20);  // 300
  BlobLabeller labeller;
  ASSERT_TRUE(labeller.configure(130, 30).is_ok());
  ASSERT_EQ(labeller.label(m.view, true, {0, 0, 130, 30}), 2);
  const auto blobs = labeller.blobs();
  EXPECT_EQ(blobs[0].area_px, 29);
  EXPECT_EQ(blobs[0].box.x1, 7);
  EXPECT_EQ(blobs[1].area_px, 300);
  EXPECT_EQ(blobs[1].box.x0, 100);
}

TEST(BlobLabeller, FindsAHoleAsAClearBlobAwayFromTheEdge) {
  Mask m(64, 64), filled(64, 64);
  m.rect(10, 10, 40, 40);
  m.rect(20, 20, 25, 25, false);  // a 5x5 hole
  m.rect(30, 36, 35, 40, false);  // a notch open to the outside (not a hole)
  BlobLabeller labeller;
  ASSERT_TRUE(labeller.configure(64, 64).is_ok());
  const int n = labeller.label(m.view, false, {10, 10, 40, 40});
  int holes = 0;
  for (int i = 0; i < n; ++i) {
    if (!labeller.blobs()[i].touches_edge) {
      ++holes;
      EXPECT_EQ(labeller.blobs()[i].area_px, 25);
      labeller.select(i);
    }
  }
  EXPECT_EQ(holes, 1);
  labeller.paint_selected(filled.view);
  EXPECT_EQ(filled.count(), 25);
  EXPECT_TRUE(filled.view.get(22, 22));
}

TEST(LumaDownsampler, KeepsAspectAndAveragesBoxes) {
  int w = 0, h = 0;
  processing_size_for(640, 360, 320, 0, w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 180);
  processing_size_for(640, 480, 320, 0, w, h);
  EXPECT_EQ(h, 240);
  processing_size_for(1920, 1080, 320, 0, w, h);
  EXPECT_EQ(h, 180);
  processing_size_for(200, 100, 320, 0, w, h);
  EXPECT_EQ(w, 200);
  EXPECT_EQ(h, 100);

  // A 6x6 block pattern averaged by the generic path and a 2x2 by the fast one.
  std::vector<std::uint8_t> in(12 * 12);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x)
      in[y * 12 + x] = static_cast<std::uint8_t>((x / 6 + y / 6) * 60 + (x + y) % 2);
  LumaDownsampler area, half;
  std::vector<std::uint8_t> out2(4), out6(36);
  ASSERT_TRUE(area.configure(12, 12, 2, 2).is_ok());
  area.run({in.data(), 12, 12, 12}, {out2.data(), 2, 2, 2});
  EXPECT_EQ(out2,
            (std::vector<std::uint8_t>{1, 61, 61, 121}));  // (18 * 0 + 18 * 1 + 18) / 36 rounds up
  ASSERT_TRUE(half.configure(12, 12, 6, 6).is_ok());
  half.run({in.data(), 12, 12, 12}, {out6.data(), 6, 6, 6});
  EXPECT_EQ(out6[0], 1);  // (0 + 1 + 1 + 0 + 2) / 4 rounded
  EXPECT_EQ(out6[35], 121);
  EXPECT_FALSE(half.configure(12, 12, 24, 24).is_ok());  // never upsamples
}

}  // namespace
}  // namespace stridecam
