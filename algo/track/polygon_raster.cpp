#include "algo/track/polygon_raster.hpp"

#include <cmath>

#include "algo/core/check.hpp"

namespace stridecam {

// A plain word loop, kept from becoming a memset call: the ranges are a few
// hundred words, where glibc's x86 memset takes `rep stosb`, which callgrind
// counts per byte (and which has a start-up cost on real cores too).
[[gnu::optimize("no-tree-loop-distribute-patterns")]] void clear_rows(const BitMaskView& mask,
                                                                      RowRange rows) {
  if (rows.empty()) return;
  std::uint64_t* words = mask.row(rows.first);
  const std::size_t count = static_cast<std::size_t>(rows.last - rows.first) *
                            static_cast<std::size_t>(mask.words_per_row);
  // Rows are whole 128-bit vectors (BitMaskView), so words come in pairs.
#pragma GCC unroll 4
  for (std::size_t i = 0; i < count; i += 2) {
    words[i] = 0;
    words[i + 1] = 0;
  }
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
  int next(int i) const { return (i + step + n) % n; }
  void update() {
    const float dy = v[b].y - v[a].y;
    slope = dy > 0 ? (v[b].x - v[a].x) / dy : 0.0F;
  }
  // x of this side at row centre yc (v[top].y <= yc < v[bottom].y).
  float x_at(float yc) {
    while (v[b].y <= yc && b != bottom) {
      a = b;
      b = next(b);
      update();
    }
    return v[a].x + (yc - v[a].y) * slope;
  }
};

}  // namespace

void PolygonRasterizer::draw(const ConvexPolygon& polygon, const Rigid2& transform,
                             const BitMaskView& mask, RowRange* drawn) const {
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
  const float width_f = static_cast<float>(mask.width);
  for (int y = row_first; y < row_last; ++y) {
    const float yc = static_cast<float>(y) + 0.5F;
    const float xa = left.x_at(yc);
    const float xb = right.x_at(yc);
    float xl = xa < xb ? xa : xb;
    float xr = xa < xb ? xb : xa;
    // Pixels whose centre x + 0.5 lies in [xl, xr).
    if (xl < 0.0F) xl = 0.0F;
    if (xr > width_f) xr = width_f;
    if (xl >= xr) continue;
    const int x_first = static_cast<int>(xl + 0.5F);
    const int x_last = static_cast<int>(xr + 0.5F) - 1;
    if (x_first > x_last) continue;
    set_bit_span(mask.row(y), x_first, x_last);
  }
  drawn->include(row_first, row_last);
}

}  // namespace stridecam
