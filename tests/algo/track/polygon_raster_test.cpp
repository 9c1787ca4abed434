#include "algo/track/polygon_raster.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "algo/track/fast_trig.hpp"
#include "tests/algo/track/polygon_raster_reference.hpp"

namespace stridecam {
namespace {

struct Canvas {
  Canvas(int w, int h)
      : words(BitMaskView::words_for(w, h), 0), mask(BitMaskView::over(words, w, h)) {}
  std::uint64_t count() const {
    std::uint64_t n = 0;
    for (std::uint64_t word : words)
      n += static_cast<std::uint64_t>(std::popcount(word));
    return n;
  }
  std::vector<std::uint64_t> words;
  BitMaskView mask;
};

ConvexPolygon rectangle(float x0, float y0, float x1, float y1) {
  ConvexPolygon p;
  p.count = 4;
  p.vertices[0] = {x0, y0};
  p.vertices[1] = {x1, y0};
  p.vertices[2] = {x1, y1};
  p.vertices[3] = {x0, y1};
  return p;
}

TEST(PolygonRaster, AxisAlignedRectangleCoversExactlyItsPixels) {
  Canvas c(200, 50);
  RowRange rows;
  PolygonRasterizer().draw(rectangle(60, 10, 140, 20), Rigid2{}, c.mask, &rows);
  EXPECT_EQ(c.count(), 80U * 10U);  // spans two 64-bit words
  EXPECT_EQ(rows.first, 10);
  EXPECT_EQ(rows.last, 20);
  EXPECT_TRUE(c.mask.get(60, 10));
  EXPECT_TRUE(c.mask.get(139, 19));
  EXPECT_FALSE(c.mask.get(140, 19));
  EXPECT_FALSE(c.mask.get(59, 10));
}

TEST(PolygonRaster, RotatedAreaMatchesTheGeometry) {
  for (float deg : {0.0F, 17.0F, 45.0F, 90.0F, 133.0F, -61.0F}) {
    Canvas c(320, 180);
    Rigid2 r;
    sin_cos(deg * 0.0174532925F, &r.s, &r.c);
    // Rotate about (160, 90).
    r.tx = 160 - (r.c * 160 - r.s * 90);
    r.ty = 90 - (r.s * 160 + r.c * 90);
    RowRange rows;
    PolygonRasterizer().draw(rectangle(130, 80, 190, 100), r, c.mask, &rows);
    EXPECT_NEAR(static_cast<double>(c.count()), 1200.0, 1200.0 * 0.04) << deg;
  }
}

TEST(PolygonRaster, ClipsAtTheBorders) {
  Canvas c(100, 40);
  RowRange rows;
  PolygonRasterizer().draw(rectangle(-50, -10, 30, 15), Rigid2{}, c.mask, &rows);
  EXPECT_EQ(c.count(), 30U * 15U);
  PolygonRasterizer().draw(rectangle(90, 30, 150, 80), Rigid2{}, c.mask, &rows);
  EXPECT_EQ(c.count(), 30U * 15U + 10U * 10U);
  EXPECT_EQ(rows.first, 0);
  EXPECT_EQ(rows.last, 40);
}

// y_bottom + 0.5 rounds up to 1 for a bottom vertex just below 0.5, so row
// 0's centre lies past it, where the flat bottom edge's line runs 30 px left
// of the mask: the row must be clipped (the reference's span, nothing
// written before the row), though every vertex is well inside.
TEST(PolygonRaster, ClipsARowCentrePastAFlatBottomEdge) {
  Canvas fast(64, 9);
  Canvas ref(64, 9);
  // The drawn mask starts at the canvas's second row: its row 0's word -1 is
  // the canvas's row 0, so a write before the row shows.
  const std::size_t row_words = static_cast<std::size_t>(fast.mask.words_per_row);
  const BitMaskView fast_view = BitMaskView::over(std::span(fast.words).subspan(row_words), 64, 8);
  const BitMaskView ref_view = BitMaskView::over(std::span(ref.words).subspan(row_words), 64, 8);
  const float y_bottom = std::nextafter(0.5F, 0.0F);
  ASSERT_EQ(y_bottom + 0.5F, 1.0F);
  ConvexPolygon p;
  p.count = 3;
  p.vertices[0] = {40.0F, -10.0F};
  p.vertices[1] = {40.0F, std::nextafter(y_bottom, 0.0F)};
  p.vertices[2] = {5.0F, y_bottom};
  RowRange fast_rows;
  RowRange ref_rows;
  PolygonRasterizer().draw(p, Rigid2{}, fast_view, &fast_rows);
  reference::draw(p, Rigid2{}, ref_view, &ref_rows);
  EXPECT_EQ(fast.words, ref.words);
  EXPECT_EQ(fast_rows.first, ref_rows.first);
  EXPECT_EQ(fast_rows.last, ref_rows.last);
  EXPECT_EQ(ref_rows.last, 1);
}

// A convex polygon: n points around an ellipse, at sorted random angles.
ConvexPolygon random_convex(std::mt19937& rng, float width, float height) {
  std::uniform_real_distribution<float> unit(0.0F, 1.0F);
  ConvexPolygon p;
  p.count = 3 + static_cast<int>(unit(rng) * (ConvexPolygon::kMaxVertices - 3 + 0.999F));
  const float cx = -0.2F * width + 1.4F * width * unit(rng);
  const float cy = -0.2F * height + 1.4F * height * unit(rng);
  const float rx = 0.5F + 60.0F * unit(rng);
  const float ry = 0.5F + 60.0F * unit(rng);
  // Increasing angles below 2 pi: cumulative random steps, normalised.
  float steps[ConvexPolygon::kMaxVertices + 1];
  float total = 0;
  for (int i = 0; i <= p.count; ++i) {
    steps[i] = 0.05F + unit(rng);
    total += steps[i];
  }
  float angles[ConvexPolygon::kMaxVertices];
  float sum = 0;
  for (int i = 0; i < p.count; ++i) {
    sum += steps[i];
    angles[i] = 6.2831853F * sum / total;
  }
  for (int i = 0; i < p.count; ++i) {
    float s = 0;
    float c = 0;
    sin_cos(angles[i], &s, &c);
    p.vertices[i] = {cx + rx * c, cy + ry * s};
  }
  return p;
}

TEST(PolygonRaster, MatchesTheReferenceRasterizerBitForBit) {
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<float> unit(0.0F, 1.0F);
  std::uint64_t drawn_px = 0;
  for (const auto& [w, h] : {std::pair{200, 150}, std::pair{384, 216}, std::pair{64, 40}}) {
    Canvas fast(w, h);
    Canvas ref(w, h);
    ColumnRange columns;  // of every draw since the canvas was last cleared
    for (int trial = 0; trial < 3000; ++trial) {
      Rigid2 r;
      sin_cos(6.2831853F * unit(rng), &r.s, &r.c);
      r.tx = 40.0F * (unit(rng) - 0.5F);
      r.ty = 40.0F * (unit(rng) - 0.5F);
      if (trial % 4 == 0) r = Rigid2{};
      const ConvexPolygon p = random_convex(rng, static_cast<float>(w), static_cast<float>(h));
      RowRange fast_rows;
      RowRange ref_rows;
      PolygonRasterizer().draw(p, r, fast.mask, &fast_rows, &columns);
      reference::draw(p, r, ref.mask, &ref_rows);
      ASSERT_EQ(fast.words, ref.words) << w << "x" << h << " trial " << trial;
      ASSERT_EQ(fast_rows.first, ref_rows.first) << trial;
      ASSERT_EQ(fast_rows.last, ref_rows.last) << trial;
      drawn_px += fast.count();
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const bool outside = x < columns.first || x >= columns.last;
          ASSERT_FALSE(outside && fast.mask.get(x, y)) << x << "," << y << " trial " << trial;
        }
      }
      if (trial % 8 == 7) {  // start over now and then, so sparse masks get tested too
        clear_rows(fast.mask, {0, h});
        clear_rows(ref.mask, {0, h});
        columns = {};
      }
    }
  }
  EXPECT_GT(drawn_px, 1000000U);  // the polygons are not all off the canvas
}

TEST(FastTrig, MatchesLibmClosely) {
  for (float a = -7.0F; a <= 7.0F; a += 0.001F) {
    float s = 0;
    float co = 0;
    sin_cos(a, &s, &co);
    ASSERT_NEAR(s, std::sin(static_cast<double>(a)), 5e-7) << a;
    ASSERT_NEAR(co, std::cos(static_cast<double>(a)), 5e-7) << a;
  }
}

}  // namespace
}  // namespace stridecam
