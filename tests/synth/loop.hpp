// Clips longer than the trial: the motion between two right foot strikes,
// repeated, with a short cross-fade before the seam so positions and
// velocities stay continuous. Events repeat with the loop period.
#pragma once

#include <vector>

#include "tests/synth/motion.hpp"

namespace stridecam::synth {

class MotionLoop {
 public:
  // Picks the longest span between right foot strikes that leaves
  // `blend_s` of motion before its start for the cross-fade.
  Status configure(const Motion* motion, double blend_s = 0.2);

  double period_s() const { return t1_ - t0_; }
  double start_s() const { return t0_; }  // loop time 0 = this time of the source
  // Pose at loop time tau (any tau >= 0; wraps with the period).
  PointSet sample(double tau_s) const;
  // The source's time at loop time tau (for mapping to the force-plate events).
  double source_time(double tau_s) const;
  // Events at loop times in [from_s, to_s), in order.
  std::vector<GaitEvent> events_between(double from_s, double to_s) const;

 private:
  const Motion* motion_ = nullptr;
  double t0_ = 0.0, t1_ = 0.0, blend_s_ = 0.2;
};

}  // namespace stridecam::synth
