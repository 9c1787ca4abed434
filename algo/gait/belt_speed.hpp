// The metric side of the running plane without a measuring tape: the belt's
// speed from the stance foot, which the belt carries backwards, and the image
// scale from the runner's leg length when only the body height is known.
#pragma once

#include <optional>
#include <span>

#include "algo/gait/gait_events.hpp"

namespace stridecam {

// foot_x_px: per frame, the horizontal position of a point fixed on the foot
// (the heel-toe midpoint), NaN where untracked. Fits a line over the middle
// 60 % of each contact and returns the median slope (px/s, signed: negative
// when the foot moves towards smaller x).
std::optional<double> stance_foot_velocity_px_per_s(std::span<const double> foot_x_px,
                                                    std::span<const ContactInterval> contacts,
                                                    double fps);

// Thigh (hip-knee) + shank (knee-ankle) as a fraction of body height
// (Drillis & Contini 1966: 0.245 + 0.246).
inline constexpr double kLegLengthPerHeight = 0.491;

// Image scale at the running plane from the median leg length in pixels.
double px_per_m_from_leg_length(double median_leg_length_px, double subject_height_m);

// A treadmill runner stays in place: false when the hip travels across more
// than `max_travel_legs` leg lengths over the clip.
bool looks_like_treadmill(std::span<const double> hip_x_px, double leg_length_px,
                          double max_travel_legs = 1.5);

}  // namespace stridecam
