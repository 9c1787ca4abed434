// Spatio-temporal parameters per stride and per side from the gait events.
// A stride of side s runs from a foot strike of s to its next one and is
// complete when it holds, in order, s's toe-off and the other foot's strike:
//   contact  = toe-off(s) - strike(s)
//   flight   = strike(other) - toe-off(s)       (0 if the feet overlap)
//   step     = strike(other) - strike(s)
//   stride frequency = 1 / stride time, cadence = 2 * 60 / stride time
//   duty factor = contact / stride time
// On a treadmill, stride length = belt speed * stride time (= v / f), step
// length = belt speed * step time, and the stride angle (Santos-Concejero et
// al. 2014) is atan(4 h / step length) with the flight parabola's height
// h = g * flight^2 / 8.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "algo/gait/gait_events.hpp"

namespace stridecam {

inline constexpr double kGravityMps2 = 9.80665;

double flight_parabola_height_m(double flight_time_s);
double stride_angle_deg(double flight_time_s, double step_length_m);

struct Stride {
  Side side = kRight;
  double strike_s = 0, toe_off_s = 0, other_strike_s = 0, next_strike_s = 0;
  double stride_time_s = 0, contact_time_s = 0, flight_time_s = 0, step_time_s = 0;
  // Treadmill only (a belt speed is known); NaN otherwise.
  double stride_length_m = 0, step_length_m = 0, stride_angle_deg = 0;
};

// Strides longer than 1.5x the median stride time span a tracking gap and are
// dropped. belt_speed_mps empty: the lengths and the angle are NaN.
std::vector<Stride> strides_from_events(std::span<const GaitEvent> events,
                                        std::optional<double> belt_speed_mps);

// For a clip too short to hold a complete stride (a runner passing by): the
// whole steps, each a strike, its toe-off and the other foot's next strike
// (with no strike of the same foot between), as Strides whose stride time is
// taken as two steps (next_strike_s NaN). Steps longer than 1.5x the median
// step time span a tracking gap and are dropped.
std::vector<Stride> steps_from_events(std::span<const GaitEvent> events,
                                      std::optional<double> belt_speed_mps);

struct Stat {
  double mean = 0, sd = 0;  // NaN when n == 0; sd 0 when n == 1
  int n = 0;
};

struct GaitParameters {
  int strides = 0;
  // When no stride is complete: the whole steps the parameters come from
  // (steps_from_events; strides is then 0).
  int steps = 0;
  Stat stride_frequency_hz, cadence_spm, stride_time_s, contact_time_s, flight_time_s, step_time_s,
      duty_factor, stride_length_m, step_length_m, stride_angle_deg;
};

// Over the strides of `side` (both sides when empty). Means of ratios are
// ratios of mean times (frequency = 1 / mean stride time, duty factor = mean
// contact / mean stride time, stride angle from the mean flight and step), so
// the summary's numbers satisfy the formulas above; SDs are over strides.
GaitParameters summarize_strides(std::span<const Stride> strides, std::optional<Side> side);

}  // namespace stridecam
