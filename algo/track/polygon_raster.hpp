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

class PolygonRasterizer {
 public:
  // ORs the polygon, moved by `transform`, into `mask`; clips to the mask.
  void draw(const ConvexPolygon& polygon, const Rigid2& transform, const BitMaskView& mask,
            RowRange* drawn) const;
  void draw_segment(const SegmentShape& shape, const Rigid2& transform, const BitMaskView& mask,
                    RowRange* drawn) const {
    for (int p = 0; p < shape.polygon_count; ++p)
      draw(shape.polygons[p], transform, mask, drawn);
  }
};

// Clears rows of a mask.
void clear_rows(const BitMaskView& mask, RowRange rows);

}  // namespace stridecam
