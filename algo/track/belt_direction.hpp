// Which way the runner faces, from the belt. On a treadmill the runner stays
// in place and a foot on the belt is carried backwards at the belt's speed,
// so the stance foot's motion points behind the runner. No posture fakes it,
// whereas a side view leaves the mirrored model's fit close to the true one
// (a runner's outline is nearly the same both ways round). The cue reads the
// silhouette's two lowest rows while they lie on the belt: their centre's
// step from one frame to the next, summed over steps too small to be a new
// foot landing. Where those rows are not the feet, the tracked poses' lower
// ankle gives the same sum, kept apart (observe_ankles).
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
  // One tracked pose: its two ankles (either chain). The lower one is the
  // foot nearest the belt; its steps, while it stays the lower one and each
  // is no larger than the belt could carry it, are summed as the silhouette's
  // are. The same evidence where the silhouette's lowest rows are not the
  // feet (a blob below them, a contact shadow the belt does not carry).
  void observe_ankles(Point2f first, Point2f second);
  void no_pose() { previous_lower_ = -1; }
  // The facing the belt's travel shows, once it has travelled far enough:
  // the silhouette's lowest rows' if they have, else the tracked ankles'.
  std::optional<Facing> facing() const;
  float travel_px() const { return rows_.px; }  // summed; > 0: to the right
  int steps() const { return rows_.steps; }
  float ankle_travel_px() const { return ankles_.px; }
  int ankle_steps() const { return ankles_.steps; }

 private:
  // A sum of steps, each no larger than the belt could carry a foot.
  struct Travel {
    float px = 0.0F;
    int steps = 0;
  };
  void add_step(float step, Travel* travel) const;
  std::optional<Facing> facing_of(const Travel& travel) const;

  float max_step_px_ = 4.0F;
  float min_travel_px_ = 40.0F;
  int min_steps_ = 30;
  float previous_x_ = 0.0F;
  int previous_bottom_ = -1;
  Travel rows_;              // the silhouette's lowest rows
  int previous_lower_ = -1;  // which ankle was the lower one, -1 none
  float previous_ankle_x_ = 0.0F;
  Travel ankles_;  // the tracked lower ankle
};

}  // namespace stridecam
