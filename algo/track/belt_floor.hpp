// The floor the tracker's cost keeps the feet above (PoseCost::set_floor):
// the belt's line in the image.
//
// Each column keeps the lowest silhouette row it has seen lately (a lower
// one at once, letting go upwards at a fixed rate): over a stride the stance
// feet put the belt's row into the columns they stand in. The line has the
// belt's slope (the scene's, from the segmenter: a rolled camera slants the
// belt) and rests on the lowest of those rows at that slope, so level it is
// the lowest silhouette row of recent frames. Level on a rolled camera, it
// sat at the stance's lowest end, and a flat stance foot elsewhere on the
// belt was free to sink by the roll times its travel.
#pragma once

#include <vector>

#include "algo/core/status.hpp"
#include "algo/image/bit_mask.hpp"
#include "algo/track/pose_cost.hpp"

namespace stridecam {

class BeltFloor {
 public:
  // `release_px_per_frame`: how fast a column's row lets go upwards. Allocates.
  Status configure(int width_px, float release_px_per_frame);
  void reset();
  // One frame's silhouette (`rows` its rows, `rows.last` exclusive) and the
  // belt's slope (dy/dx).
  void observe(const BitMaskView& silhouette, RowRange rows, float slope);
  // The floor (row < 0 before any silhouette).
  FloorLine line() const;

 private:
  int width_ = 0;
  float release_px_per_frame_ = 0;
  float slope_ = 0;
  std::vector<float> lowest_;  // per column; < 0 never seen
};

}  // namespace stridecam
