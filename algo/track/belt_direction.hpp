// Which way the runner faces, from the belt. On a treadmill the runner stays
// in place and a foot on the belt is carried backwards at the belt's speed,
// so the stance foot's motion points behind the runner. No posture fakes it,
// whereas a side view leaves the mirrored model's fit close to the true one
// (a runner's outline is nearly the same both ways round). The cue reads the
// silhouette's two lowest rows while they lie on the belt: their centre's
// step from one frame to the next, summed over steps too small to be a new
// foot landing.
#pragma once

#include <optional>

#include "algo/body/body_model.hpp"
#include "algo/image/bit_mask.hpp"
#include "algo/track/polygon_raster.hpp"

namespace stridecam {

class BeltDirection {
 public:
  // `max_step_px`: a larger step of the lowest rows' centre is another foot
  // landing (or leaving), not the belt; `min_travel_px`: the summed travel
  // that decides; `min_steps`: the steps that must have been summed.
  void configure(float max_step_px, float min_travel_px, int min_steps);
  void reset();
  // One frame: the silhouette, its rows (`rows.last` exclusive) and the
  // belt's row (the lowest the feet reach; < 0 unknown).
  void observe(const BitMaskView& silhouette, RowRange rows, float floor_row);
  // The facing the belt's travel shows, once it has travelled far enough.
  std::optional<Facing> facing() const;
  float travel_px() const { return travel_px_; }  // summed; > 0: to the right
  int steps() const { return steps_; }

 private:
  float max_step_px_ = 4.0F;
  float min_travel_px_ = 40.0F;
  int min_steps_ = 30;
  float previous_x_ = 0.0F;
  int previous_bottom_ = -1;
  float travel_px_ = 0.0F;
  int steps_ = 0;
};

}  // namespace stridecam
