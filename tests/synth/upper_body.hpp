// The trial has no upper-body markers: trunk, head and arms are synthesised
// from the legs (trunk lean with a twice-per-stride oscillation, arms swinging
// in counter-phase to the legs).
#pragma once

#include "tests/synth/motion.hpp"

namespace stridecam::synth {

// Fills neck, head, shoulders, elbows, wrists (and the lumbosacral joint if
// the source has none) for every frame. Needs the right foot strikes.
void synthesize_upper_body(Motion* motion);

// Belt speed from the stance foot: minus the mean forward velocity of the
// sole point on the belt over the middle half of every contact.
double estimate_belt_speed(const Motion& motion);

// Stride phase in [0, 1) at time t: 0 at a right foot strike, linear in time
// between strikes (extrapolated with the mean stride time outside them).
double stride_phase(const Motion& motion, double t_s);

}  // namespace stridecam::synth
