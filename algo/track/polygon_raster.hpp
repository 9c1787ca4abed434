// Draws convex polygons into a bit-packed mask: a pixel is on when its centre
// lies inside. The two sides of the convex polygon are walked from its top
// vertex down, one row at a time, and each row gets one span of bits set, so
// a segment costs a few instructions per row, not per pixel.
#pragma once

#include <cstdint>
#include <span>

#include "algo/body/body_model.hpp"
#include "algo/image/bit_mask.hpp"
#include "algo/track/body_pose.hpp"

namespace stridecam {

// Rows [first, last) that were drawn into, for clearing and counting.
struct RowRange {
  int first = 0;
  int last = 0;
  void include(int y0, int y1) {
    if (y0 >= y1) return;
    if (first >= last) {
      first = y0;
      last = y1;
      return;
    }
    if (y0 < first) first = y0;
    if (y1 > last) last = y1;
  }
  bool empty() const { return first >= last; }
};

// Pixel columns [first, last) that draws may have set: the same interval.
using ColumnRange = RowRange;

// The words [first, last) of a row that hold `columns`, widened to whole
// 128-bit vectors.
struct WordWindow {
  int first = 0;
  int last = 0;
  int words() const { return last - first; }
};
inline WordWindow vector_words(ColumnRange columns) {
  if (columns.empty()) return {};
  return {(columns.first >> 7) * 2, ((columns.last + 127) >> 7) * 2};
}

class PolygonRasterizer {
 public:
  // ORs the polygon, moved by `transform`, into `mask`; clips to the mask.
  // `columns`, when given, grows to hold every column the polygon set (its
  // clipped x extent and a pixel more each side).
  void draw(const ConvexPolygon& polygon, const Rigid2& transform, const BitMaskView& mask,
            RowRange* drawn, ColumnRange* columns = nullptr) const;
  void draw_segment(const SegmentShape& shape, const Rigid2& transform, const BitMaskView& mask,
                    RowRange* drawn, ColumnRange* columns = nullptr) const {
    for (int p = 0; p < shape.polygon_count; ++p)
      draw(shape.polygons[p], transform, mask, drawn, columns);
  }
};

// Clears rows of a mask.
void clear_rows(const BitMaskView& mask, RowRange rows);
// Clears the vectors that hold `columns` in rows of a mask.
void clear_rows(const BitMaskView& mask, RowRange rows, ColumnRange columns);

}  // namespace stridecam
