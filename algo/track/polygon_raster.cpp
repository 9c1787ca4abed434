#include "algo/track/polygon_raster.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "algo/core/check.hpp"

namespace stridecam {

namespace {

// A plain word loop, kept from becoming a memset call: the ranges are a few
// hundred words, where glibc's x86 memset takes `rep stosb`, which callgrind
// counts per byte (and which has a start-up cost on real cores too).
[[gnu::optimize("no-tree-loop-distribute-patterns")]] void clear_words(std::uint64_t* words,
                                                                       std::size_t count) {
  // Rows are whole 128-bit vectors (BitMaskView), so words come in pairs.
#pragma GCC unroll 4
  for (std::size_t i = 0; i < count; i += 2) {
    words[i] = 0;
    words[i + 1] = 0;
  }
}

}  // namespace

void clear_rows(const BitMaskView& mask, RowRange rows) {
  if (rows.empty()) return;
  clear_words(mask.row(rows.first), static_cast<std::size_t>(rows.last - rows.first) *
                                        static_cast<std::size_t>(mask.words_per_row));
}

// One run of words from the window's start in the first row to its end in
// the last: the rows in between are whole, which the flat loop clears faster
// than it could skip their other words.
void clear_rows(const BitMaskView& mask, RowRange rows, ColumnRange columns) {
  const WordWindow w = vector_words(columns);
  if (rows.empty() || w.words() <= 0) return;
  clear_words(mask.row(rows.first) + w.first, static_cast<std::size_t>(rows.last - 1 - rows.first) *
                                                      static_cast<std::size_t>(mask.words_per_row) +
                                                  static_cast<std::size_t>(w.words()));
}

namespace {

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
  int next(int i) const {
    const int j = i + step;
    return j < 0 ? n - 1 : (j == n ? 0 : j);
  }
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

std::int64_t to_fixed(float x) {
  const float c = x < -kMaxSlope ? -kMaxSlope : (x > kMaxSlope ? kMaxSlope : x);
  return static_cast<std::int64_t>(c * static_cast<float>(std::int64_t{1} << kFixedBits));
}

// The first row whose centre y + 0.5 is at or below `y` (y >= 0), exactly as
// the comparison `y <= row + 0.5` decides it.
int first_row_at_or_below(float y) {
  int r = static_cast<int>(y + 0.5F);
  if (r > 0 && static_cast<float>(r - 1) + 0.5F >= y) --r;
  return r;
}

// Sets bits [x_begin, x_end) of one row (x_begin < x_end, already clipped).
inline void set_bits(std::uint64_t* row, int x_begin, int x_end) {
  const int w_first = x_begin >> 6;
  const int w_last = (x_end - 1) >> 6;
  const std::uint64_t first_mask = ~std::uint64_t{0} << (x_begin & 63);
  const std::uint64_t last_mask = ~std::uint64_t{0} >> (-x_end & 63);
  if (w_first == w_last) {
    row[w_first] |= first_mask & last_mask;
    return;
  }
  row[w_first] |= first_mask;
  for (int w = w_first + 1; w < w_last; ++w)
    row[w] = ~std::uint64_t{0};
  row[w_last] |= last_mask;
}

// The rows of a band whose sides stay inside [0, width] (no clipping): each
// row spans the pixels whose centre x + 0.5 lies in [xa, xb), in 16.16 fixed
// point, the rounding half folded into the edges. Returns the rows done.
int fill_band_unclipped(std::uint64_t* row, int words_per_row, int rows, std::int64_t xa,
                        std::int64_t da, std::int64_t xb, std::int64_t db) {
  xa += kFixedHalf;
  xb += kFixedHalf;
  for (int i = 0; i < rows; ++i, xa += da, xb += db, row += words_per_row) {
    const int x_begin = static_cast<int>(xa >> kFixedBits);
    const int x_end = static_cast<int>(xb >> kFixedBits);
    if (x_begin < x_end) set_bits(row, x_begin, x_end);
  }
  return rows;
}

}  // namespace

void PolygonRasterizer::draw(const ConvexPolygon& polygon, const Rigid2& transform,
                             const BitMaskView& mask, RowRange* drawn, ColumnRange* columns) const {
  Point2f v[ConvexPolygon::kMaxVertices];
  int top = 0;
  int bottom = 0;
  v[0] = transform.apply(polygon.vertices[0]);
  float x_min = v[0].x;
  float x_max = v[0].x;
  for (int i = 1; i < polygon.count; ++i) {
    v[i] = transform.apply(polygon.vertices[i]);
    if (v[i].y < v[top].y) top = i;
    if (v[i].y > v[bottom].y) bottom = i;
    x_min = v[i].x < x_min ? v[i].x : x_min;
    x_max = v[i].x > x_max ? v[i].x : x_max;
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
  std::uint64_t* const words = mask.words;
  const int words_per_row = mask.words_per_row;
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
    std::uint64_t* row = words + static_cast<std::ptrdiff_t>(y) * words_per_row;
    // x is linear over the band, so its ends bound every row's.
    const std::int64_t last_step = band_end - 1 - y;
    const bool inside = xa >= 0 && xa + last_step * da >= 0 && xb <= width_fixed &&
                        xb + last_step * db <= width_fixed;
    if (inside) {
      y = fill_band_unclipped(row, words_per_row, band_end - y, xa, da, xb, db) + y;
      continue;
    }
    for (; y < band_end; ++y, xa += da, xb += db, row += words_per_row) {
      // Pixels whose centre x + 0.5 lies in [xl, xr).
      const std::int64_t xl = xa < 0 ? 0 : xa;
      const std::int64_t xr = xb > width_fixed ? width_fixed : xb;
      const int x_begin = static_cast<int>((xl + kFixedHalf) >> kFixedBits);
      const int x_end = static_cast<int>((xr + kFixedHalf) >> kFixedBits);
      // (xl >= xr rounds to an empty span too.)
      if (x_begin < x_end) set_bits(row, x_begin, x_end);
    }
  }
  drawn->include(row_first, row_last);
  if (columns != nullptr) {
    // A set pixel's centre lies inside the polygon, give or take the
    // fixed-point steps (< 1/16 px): a pixel of margin each side covers it.
    const auto width_f = static_cast<float>(mask.width);
    const float lo = x_min < 1.0F ? 0.0F : (x_min > width_f ? width_f : x_min - 1.0F);
    const float hi = x_max < 0.0F ? 0.0F : (x_max + 2.0F > width_f ? width_f : x_max + 2.0F);
    columns->include(static_cast<int>(lo), static_cast<int>(hi));
  }
}

}  // namespace stridecam
