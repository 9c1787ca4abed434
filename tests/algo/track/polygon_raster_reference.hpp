// The polygon rasterizer as it was before its cost cut (commit 5664f97): the
// reference the optimised one must match bit for bit.
#pragma once

#include <cstdint>
#include <utility>

#include "algo/track/polygon_raster.hpp"

namespace stridecam::reference {

inline void set_bit_span(std::uint64_t* row, int x_first, int x_last) {
  const int w_first = x_first >> 6;
  const int w_last = x_last >> 6;
  const std::uint64_t first_mask = ~std::uint64_t{0} << (x_first & 63);
  const std::uint64_t last_mask = ~std::uint64_t{0} >> (63 - (x_last & 63));
  if (w_first == w_last) {
    row[w_first] |= first_mask & last_mask;
    return;
  }
  row[w_first] |= first_mask;
  for (int w = w_first + 1; w < w_last; ++w)
    row[w] = ~std::uint64_t{0};
  row[w_last] |= last_mask;
}

// One side of a convex polygon, walked from its top vertex to its bottom one.
struct ChainWalker {
  const Point2f* v;
  int n;
  int step;  // +1 or -1 around the polygon
  int bottom;
  int a;
  int b;
  float slope = 0;

  void start(int top) {
    a = top;
    b = next(top);
    update();
  }
  int next(int i) const { return (i + step + n) % n; }
  void update() {
    const float dy = v[b].y - v[a].y;
    slope = dy > 0 ? (v[b].x - v[a].x) / dy : 0.0F;
  }
  // Moves to the side's edge that spans row centre yc.
  void advance_to(float yc) {
    while (v[b].y <= yc && b != bottom) {
      a = b;
      b = next(b);
      update();
    }
  }
  // y where the current edge ends (the walk moves on at the first row
  // centre at or below it); the bottom edge never ends.
  float end_y(float beyond) const { return b == bottom ? beyond : v[b].y; }
  float x_at(float yc) const { return v[a].x + (yc - v[a].y) * slope; }
};

constexpr int kFixedBits = 16;
constexpr std::int64_t kFixedHalf = std::int64_t{1} << (kFixedBits - 1);
// Slopes of edges flatter than this span at most one row of a band, where
// the step is never used; the clamp keeps the conversion in range.
constexpr float kMaxSlope = 65536.0F;

inline std::int64_t to_fixed(float x) {
  const float c = x < -kMaxSlope ? -kMaxSlope : (x > kMaxSlope ? kMaxSlope : x);
  return static_cast<std::int64_t>(c * static_cast<float>(std::int64_t{1} << kFixedBits));
}

// The first row whose centre y + 0.5 is at or below `y` (y >= 0), exactly as
// the comparison `y <= row + 0.5` decides it.
inline int first_row_at_or_below(float y) {
  int r = static_cast<int>(y + 0.5F);
  if (r > 0 && static_cast<float>(r - 1) + 0.5F >= y) --r;
  return r;
}

inline void draw(const ConvexPolygon& polygon, const Rigid2& transform, const BitMaskView& mask,
                 RowRange* drawn) {
  Point2f v[ConvexPolygon::kMaxVertices];
  int top = 0;
  int bottom = 0;
  for (int i = 0; i < polygon.count; ++i) {
    v[i] = transform.apply(polygon.vertices[i]);
    if (v[i].y < v[top].y) top = i;
    if (v[i].y > v[bottom].y) bottom = i;
  }
  // Rows whose centre y + 0.5 lies in [y_top, y_bottom).
  // ceil(t - 0.5) as a truncating conversion of t + 0.5 on a clamped,
  // non-negative t (exact ties aside, the same; identical on every ISA).
  const float height_f = static_cast<float>(mask.height);
  const float y_top = v[top].y < 0.0F ? 0.0F : (v[top].y > height_f ? height_f : v[top].y);
  const float y_bottom =
      v[bottom].y < 0.0F ? 0.0F : (v[bottom].y > height_f ? height_f : v[bottom].y);
  const int row_first = static_cast<int>(y_top + 0.5F);
  int row_last = static_cast<int>(y_bottom + 0.5F);
  if (row_last > mask.height) row_last = mask.height;
  if (row_first >= row_last) return;
  ChainWalker left{v, polygon.count, 1, bottom, 0, 0};
  ChainWalker right{v, polygon.count, -1, bottom, 0, 0};
  left.start(top);
  right.start(top);
  const std::int64_t width_fixed = std::int64_t{mask.width} << kFixedBits;
  const float beyond = height_f + 1.0F;
  // Bands of rows between vertices: inside one, both sides are one edge each.
  for (int y = row_first; y < row_last;) {
    const float yc0 = static_cast<float>(y) + 0.5F;
    left.advance_to(yc0);
    right.advance_to(yc0);
    const float l_end = left.end_y(beyond);
    const float r_end = right.end_y(beyond);
    const float band_end_y = l_end < r_end ? l_end : r_end;
    int band_end = band_end_y >= beyond ? row_last : first_row_at_or_below(band_end_y);
    if (band_end > row_last) band_end = row_last;
    if (band_end <= y) band_end = y + 1;
    // Inside a band the sides are straight: step their x per row in 16.16
    // fixed point (exact adds, the same on every ISA) from the exact x at
    // the band's first row centre.
    std::int64_t xa = to_fixed(left.x_at(yc0));
    std::int64_t xb = to_fixed(right.x_at(yc0));
    std::int64_t da = to_fixed(left.slope);
    std::int64_t db = to_fixed(right.slope);
    if (xa > xb || (xa == xb && da > db)) {  // which side is left holds for the band
      std::swap(xa, xb);
      std::swap(da, db);
    }
    for (; y < band_end; ++y, xa += da, xb += db) {
      // Pixels whose centre x + 0.5 lies in [xl, xr).
      const std::int64_t xl = xa < 0 ? 0 : xa;
      const std::int64_t xr = xb > width_fixed ? width_fixed : xb;
      if (xl >= xr) continue;
      const int x_first = static_cast<int>((xl + kFixedHalf) >> kFixedBits);
      const int x_last = static_cast<int>((xr + kFixedHalf) >> kFixedBits) - 1;
      if (x_first > x_last) continue;
      set_bit_span(mask.row(y), x_first, x_last);
    }
  }
  drawn->include(row_first, row_last);
}

}  // namespace stridecam::reference
