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

constexpr int kFixedBits = 16;
constexpr std::int64_t kFixedHalf = std::int64_t{1} << (kFixedBits - 1);
// Slopes of edges flatter than this span at most one row of a band, where
// the step is never used; the clamp keeps the conversion in range.
constexpr float kMaxSlope = 65536.0F;

std::int64_t to_fixed(float x) {
  const float c = x < -kMaxSlope ? -kMaxSlope : (x > kMaxSlope ? kMaxSlope : x);
  return static_cast<std::int64_t>(c * static_cast<float>(std::int64_t{1} << kFixedBits));
}

// One edge of a side of the polygon, from its upper vertex down, with what
// every band it spans needs, worked out once per polygon, not per band.
struct SideEdge {
  float x0;  // the upper vertex
  float y0;
  float slope;        // dx / dy, 0 for a horizontal edge
  float end_y;        // the lower vertex's y; past the mask for the side's last edge
  std::int64_t step;  // the slope in 16.16 fixed point
};

// The edges of one side, from vertex `top` to vertex `bottom` (top != bottom),
// going kDir (+1 or -1) around the polygon.
template <int kDir>
void build_side(const Point2f* v, int n, int top, int bottom, float beyond, SideEdge* out) {
  int b = top;
  Point2f upper = v[top];
  do {
    b = kDir > 0 ? (b + 1 == n ? 0 : b + 1) : (b == 0 ? n - 1 : b - 1);
    const Point2f lower = v[b];
    const float dy = lower.y - upper.y;
    const float slope = dy > 0 ? (lower.x - upper.x) / dy : 0.0F;
    *out++ = {upper.x, upper.y, slope, lower.y, to_fixed(slope)};
    upper = lower;
  } while (b != bottom);
  out[-1].end_y = beyond;  // the side's last edge never ends
}

// The first row whose centre y + 0.5 is at or below `y` (y >= 0), exactly as
// the comparison `y <= row + 0.5` decides it.
int first_row_at_or_below(float y) {
  int r = static_cast<int>(y + 0.5F);
  if (r > 0 && static_cast<float>(r - 1) + 0.5F >= y) --r;
  return r;
}

// Sets bits [x_begin, x_end) of one row, both clipped to [0, width]; an empty
// span (x_begin >= x_end) sets nothing, so callers need not test for it: in
// one word its mask is 0 (x_end's bit index is then above 0 and at most
// x_begin's), and across words the last comes before the first.
inline void set_bits(std::uint64_t* row, std::int64_t x_begin, std::int64_t x_end) {
  const std::int64_t w_first = x_begin >> 6;
  const std::int64_t w_last = (x_end - 1) >> 6;
  const std::uint64_t first_mask = ~std::uint64_t{0} << (x_begin & 63);
  const std::uint64_t last_mask = ~std::uint64_t{0} >> (-x_end & 63);
  if (w_first == w_last) [[likely]] {  // most spans: a limb is narrower than a word
    row[w_first] |= first_mask & last_mask;
    return;
  }
  if (w_last < w_first) return;
  row[w_first] |= first_mask;
  for (std::int64_t w = w_first + 1; w < w_last; ++w)
    row[w] = ~std::uint64_t{0};
  row[w_last] |= last_mask;
}

// The rows [row, row_end) of a band whose sides stay inside [0, width] (no
// clipping): each row spans the pixels whose centre x + 0.5 lies in [xa, xb),
// in 16.16 fixed point, the rounding half folded into the edges.
void fill_band_unclipped(std::uint64_t* row, std::ptrdiff_t words_per_row,
                         const std::uint64_t* row_end, std::int64_t xa, std::int64_t da,
                         std::int64_t xb, std::int64_t db) {
  xa += kFixedHalf;
  xb += kFixedHalf;
  for (; row != row_end; row += words_per_row, xa += da, xb += db) {
    set_bits(row, xa >> kFixedBits, xb >> kFixedBits);
  }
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
  const std::int64_t width_fixed = std::int64_t{mask.width} << kFixedBits;
  std::uint64_t* const words = mask.words;
  const int words_per_row = mask.words_per_row;
  // The last edge of each side ends past every row centre, so the walk down a
  // side needs no end test.
  const float beyond = height_f + 1.0F;
  // Every row's sides lie between the vertices' x extremes, give or take the
  // fixed-point steps (< 1/16 px): a pixel of margin keeps them inside the
  // mask without a test per band. That needs every row centre within the
  // polygon's y extent: the last one can pass the bottom vertex where
  // y_bottom + 0.5 rounds up to a whole row (y_bottom just below 0.5), and
  // a flat bottom edge then reaches far beyond its ends.
  const auto width_f = static_cast<float>(mask.width);
  const bool whole_polygon_inside = x_min >= 1.0F && x_max <= width_f - 1.0F &&
                                    static_cast<float>(row_last) - 0.5F <= v[bottom].y;
  SideEdge left_edges[ConvexPolygon::kMaxVertices];
  SideEdge right_edges[ConvexPolygon::kMaxVertices];
  build_side<1>(v, polygon.count, top, bottom, beyond, left_edges);
  build_side<-1>(v, polygon.count, top, bottom, beyond, right_edges);
  const SideEdge* left = left_edges;
  const SideEdge* right = right_edges;
  // Bands of rows between vertices: inside one, both sides are one edge each.
  for (int y = row_first; y < row_last;) {
    const float yc0 = static_cast<float>(y) + 0.5F;
    while (left->end_y <= yc0)
      ++left;  // to the edges that span row centre yc0
    while (right->end_y <= yc0)
      ++right;
    const float band_end_y = left->end_y < right->end_y ? left->end_y : right->end_y;
    int band_end = band_end_y >= beyond ? row_last : first_row_at_or_below(band_end_y);
    if (band_end > row_last) band_end = row_last;
    if (band_end <= y) band_end = y + 1;
    // Inside a band the sides are straight: step their x per row in 16.16
    // fixed point (exact adds, the same on every ISA) from the exact x at
    // the band's first row centre.
    std::int64_t xa = to_fixed(left->x0 + (yc0 - left->y0) * left->slope);
    std::int64_t xb = to_fixed(right->x0 + (yc0 - right->y0) * right->slope);
    std::int64_t da = left->step;
    std::int64_t db = right->step;
    if (xa > xb || (xa == xb && da > db)) {  // which side is left holds for the band
      std::swap(xa, xb);
      std::swap(da, db);
    }
    std::uint64_t* row = words + static_cast<std::ptrdiff_t>(y) * words_per_row;
    // x is linear over the band, so its ends bound every row's.
    const std::int64_t last_step = band_end - 1 - y;
    const bool inside =
        whole_polygon_inside || (xa >= 0 && xa + last_step * da >= 0 && xb <= width_fixed &&
                                 xb + last_step * db <= width_fixed);
    if (inside) {
      fill_band_unclipped(row, words_per_row,
                          row + static_cast<std::ptrdiff_t>(band_end - y) * words_per_row, xa, da,
                          xb, db);
      y = band_end;
      continue;
    }
    for (; y < band_end; ++y, xa += da, xb += db, row += words_per_row) {
      // Pixels whose centre x + 0.5 lies in [xl, xr).
      const std::int64_t xl = xa < 0 ? 0 : xa;
      const std::int64_t xr = xb > width_fixed ? width_fixed : xb;
      const int x_begin = static_cast<int>((xl + kFixedHalf) >> kFixedBits);
      const int x_end = static_cast<int>((xr + kFixedHalf) >> kFixedBits);
      // (xl >= xr rounds to an empty span too.)
      set_bits(row, x_begin, x_end);
    }
  }
  drawn->include(row_first, row_last);
  if (columns != nullptr) {
    // A set pixel's centre lies inside the polygon, give or take the
    // fixed-point steps (< 1/16 px): a pixel of margin each side covers it.
    const float lo = x_min < 1.0F ? 0.0F : (x_min > width_f ? width_f : x_min - 1.0F);
    const float hi = x_max < 0.0F ? 0.0F : (x_max + 2.0F > width_f ? width_f : x_max + 2.0F);
    columns->include(static_cast<int>(lo), static_cast<int>(hi));
  }
}

}  // namespace stridecam
