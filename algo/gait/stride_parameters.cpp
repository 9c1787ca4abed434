#include "algo/gait/stride_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "algo/core/math_constants.hpp"

namespace stridecam {
namespace {

const GaitEvent* first_after(std::span<const GaitEvent> events, double t, Side side,
                             GaitEventType type) {
  for (const GaitEvent& e : events)
    if (e.time_s > t && e.side == side && e.type == type) return &e;
  return nullptr;
}

Stat stat_of(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.sd = kNaN;
    return s;
  }
  double sum = 0;
  for (double x : v)
    sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v)
    ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

}  // namespace

double flight_parabola_height_m(double flight_time_s) {
  return kGravityMps2 * flight_time_s * flight_time_s / 8.0;
}

double stride_angle_deg(double flight_time_s, double step_length_m) {
  const double h = flight_parabola_height_m(flight_time_s);
  return std::atan(4.0 * h / step_length_m) * 180.0 / std::numbers::pi;
}

namespace {

void set_lengths(std::optional<double> belt_speed_mps, Stride& s) {
  if (belt_speed_mps) {
    s.stride_length_m = *belt_speed_mps * s.stride_time_s;
    s.step_length_m = *belt_speed_mps * s.step_time_s;
    s.stride_angle_deg = stride_angle_deg(s.flight_time_s, s.step_length_m);
  } else {
    s.stride_length_m = s.step_length_m = s.stride_angle_deg = kNaN;
  }
}

// Drops the entries whose `time` exceeds 1.5x the median (a tracking gap: a
// strike missed) or falls short of the median / 1.5 (a false strike in swing
// split one).
void drop_irregular(std::vector<Stride>& strides, double Stride::*time) {
  if (strides.empty()) return;
  std::vector<double> times;
  for (const Stride& s : strides)
    times.push_back(s.*time);
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  const double median = times[times.size() / 2];
  std::erase_if(strides,
                [&](const Stride& s) { return s.*time > 1.5 * median || 1.5 * s.*time < median; });
}

}  // namespace

std::vector<Stride> steps_from_events(std::span<const GaitEvent> events,
                                      std::optional<double> belt_speed_mps) {
  std::vector<Stride> steps;
  for (const GaitEvent& strike : events) {
    if (strike.type != GaitEventType::kFootStrike) continue;
    const Side side = strike.side;
    const Side other = side == kRight ? kLeft : kRight;
    const GaitEvent* off = first_after(events, strike.time_s, side, GaitEventType::kToeOff);
    const GaitEvent* other_strike =
        first_after(events, strike.time_s, other, GaitEventType::kFootStrike);
    if (!off || !other_strike) continue;
    const GaitEvent* next = first_after(events, strike.time_s, side, GaitEventType::kFootStrike);
    if (next && (next->time_s < other_strike->time_s || next->time_s < off->time_s)) continue;
    Stride s;
    s.side = side;
    s.strike_s = strike.time_s;
    s.toe_off_s = off->time_s;
    s.other_strike_s = other_strike->time_s;
    s.next_strike_s = kNaN;
    s.step_time_s = other_strike->time_s - strike.time_s;
    s.stride_time_s = 2.0 * s.step_time_s;
    s.contact_time_s = off->time_s - strike.time_s;
    s.flight_time_s = std::max(0.0, other_strike->time_s - off->time_s);
    set_lengths(belt_speed_mps, s);
    steps.push_back(s);
  }
  drop_irregular(steps, &Stride::step_time_s);
  return steps;
}

std::vector<Stride> strides_from_events(std::span<const GaitEvent> events,
                                        std::optional<double> belt_speed_mps) {
  std::vector<Stride> strides;
  for (const GaitEvent& strike : events) {
    if (strike.type != GaitEventType::kFootStrike) continue;
    const Side side = strike.side;
    const Side other = side == kRight ? kLeft : kRight;
    const GaitEvent* next = first_after(events, strike.time_s, side, GaitEventType::kFootStrike);
    const GaitEvent* off = first_after(events, strike.time_s, side, GaitEventType::kToeOff);
    const GaitEvent* other_strike =
        first_after(events, strike.time_s, other, GaitEventType::kFootStrike);
    if (!next || !off || !other_strike) continue;
    if (off->time_s >= next->time_s || other_strike->time_s >= next->time_s) continue;
    Stride s;
    s.side = side;
    s.strike_s = strike.time_s;
    s.toe_off_s = off->time_s;
    s.other_strike_s = other_strike->time_s;
    s.next_strike_s = next->time_s;
    s.stride_time_s = next->time_s - strike.time_s;
    s.contact_time_s = off->time_s - strike.time_s;
    s.flight_time_s = std::max(0.0, other_strike->time_s - off->time_s);
    s.step_time_s = other_strike->time_s - strike.time_s;
    set_lengths(belt_speed_mps, s);
    strides.push_back(s);
  }
  drop_irregular(strides, &Stride::stride_time_s);
  return strides;
}

GaitParameters summarize_strides(std::span<const Stride> strides, std::optional<Side> side) {
  std::vector<double> freq, cadence, stride_t, contact, flight, step_t, duty, length, step_len,
      angle;
  for (const Stride& s : strides) {
    if (side && s.side != *side) continue;
    freq.push_back(1.0 / s.stride_time_s);
    cadence.push_back(120.0 / s.stride_time_s);
    stride_t.push_back(s.stride_time_s);
    contact.push_back(s.contact_time_s);
    flight.push_back(s.flight_time_s);
    step_t.push_back(s.step_time_s);
    duty.push_back(s.contact_time_s / s.stride_time_s);
    if (std::isfinite(s.stride_length_m)) {
      length.push_back(s.stride_length_m);
      step_len.push_back(s.step_length_m);
      angle.push_back(s.stride_angle_deg);
    }
  }
  GaitParameters p;
  p.strides = static_cast<int>(stride_t.size());
  p.stride_frequency_hz = stat_of(freq);
  p.cadence_spm = stat_of(cadence);
  p.stride_time_s = stat_of(stride_t);
  p.contact_time_s = stat_of(contact);
  p.flight_time_s = stat_of(flight);
  p.step_time_s = stat_of(step_t);
  p.duty_factor = stat_of(duty);
  p.stride_length_m = stat_of(length);
  p.step_length_m = stat_of(step_len);
  p.stride_angle_deg = stat_of(angle);
  // Means that are ratios come from the mean times, so the published numbers
  // agree with each other (stride length = v / f exactly); SDs are per stride.
  if (p.strides > 0) {
    p.stride_frequency_hz.mean = 1.0 / p.stride_time_s.mean;
    p.cadence_spm.mean = 120.0 / p.stride_time_s.mean;
    p.duty_factor.mean = p.contact_time_s.mean / p.stride_time_s.mean;
  }
  if (p.step_length_m.n > 0)
    p.stride_angle_deg.mean = stride_angle_deg(p.flight_time_s.mean, p.step_length_m.mean);
  return p;
}

}  // namespace stridecam
