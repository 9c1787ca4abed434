#include "algo/gait/gait_events.hpp"

#include <algorithm>
#include <cmath>

namespace stridecam {
namespace {

bool on_belt(double c, double threshold) {
  return std::isfinite(c) && c < threshold;
}

// Fractional frame where the clearance crosses the threshold between a and a+1.
double crossing(std::span<const double> c, std::size_t a, double threshold) {
  const double d = c[a] - c[a + 1];
  if (d == 0) return static_cast<double>(a) + 0.5;
  const double u = std::clamp((c[a] - threshold) / d, 0.0, 1.0);
  return static_cast<double>(a) + u;
}

// The toe-off of the contact [first, j] (c[j + 1] >= leave): where the
// clearance rises through `level` for the last time before the leave
// crossing, or for the first time after it (unless the foot is back on the
// belt first, or min_swing_s has passed: as the live detector).
double toe_off_frame(std::span<const double> c, std::size_t first, std::size_t j, double leave,
                     const GaitEventOptions& o) {
  const double level = o.toe_off_threshold;
  if (level <= 0 || level == leave) return crossing(c, j, leave);
  std::size_t k = j;
  if (level < leave) {
    while (k > first && !(c[k] < level))
      --k;
    return c[k] < level ? crossing(c, k, level) : crossing(c, j, leave);
  }
  const double last = static_cast<double>(j) + o.min_swing_s * o.fps;
  while (k + 2 < c.size() && std::isfinite(c[k + 2]) && c[k + 1] < level &&
         c[k + 1] >= o.contact_threshold && static_cast<double>(k + 1) < last)
    ++k;
  return c[k + 1] >= level ? crossing(c, k, level) : crossing(c, j, leave);
}

// The strike of the contact whose clearance crossing is at `start` and whose
// last frame on the belt is j: where the foot's forward speed falls through
// -landed_speed, searched forwards to j from a foot still faster than that
// at `start`, or backwards for up to landed_lead_s from one already slower;
// `start` where the speed is unknown or does not cross in reach.
double belt_motion_strike_frame(std::span<const double> v, double start, std::size_t j,
                                const GaitEventOptions& o) {
  if (o.landed_speed <= 0 || v.size() <= j) return start;
  const auto a = static_cast<std::size_t>(start);
  if (a + 1 >= v.size() || !std::isfinite(v[a]) || !std::isfinite(v[a + 1])) return start;
  const double at_start = v[a] + (start - static_cast<double>(a)) * (v[a + 1] - v[a]);
  const double level = -o.landed_speed;
  if (at_start > level) {
    for (std::size_t k = a + 1; k <= j; ++k) {
      if (!std::isfinite(v[k])) return start;
      if (v[k] <= level) return crossing(v, k - 1, level);
    }
    return start;
  }
  const auto lead = static_cast<std::size_t>(std::max(0.0, o.landed_lead_s * o.fps));
  for (std::size_t back = 0; back <= lead && back <= a; ++back) {
    const std::size_t k = a - back;
    if (!std::isfinite(v[k])) return start;
    if (v[k] > level) return std::min(start, crossing(v, k, level));
  }
  return start;
}

}  // namespace

std::vector<ContactInterval> find_contacts(std::span<const double> c, const GaitEventOptions& o,
                                           std::span<const double> forward_speed) {
  std::vector<ContactInterval> runs;
  const std::size_t n = c.size();
  const double leave = std::max(o.contact_threshold, o.leave_threshold);
  std::size_t i = 0;
  while (i < n) {
    if (!on_belt(c[i], o.contact_threshold)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < n && on_belt(c[j + 1], leave))
      ++j;
    ContactInterval run;
    run.start_seen = i > 0 && std::isfinite(c[i - 1]);
    run.end_seen = j + 1 < n && std::isfinite(c[j + 1]);
    run.start_frame =
        run.start_seen ? crossing(c, i - 1, o.contact_threshold) : static_cast<double>(i);
    if (run.start_seen)
      run.start_frame = belt_motion_strike_frame(forward_speed, run.start_frame, j, o);
    run.lift_frame = run.end_seen ? crossing(c, j, leave) : static_cast<double>(j);
    run.end_frame = run.end_seen ? toe_off_frame(c, i, j, leave, o) : run.lift_frame;
    runs.push_back(run);
    i = j + 1;
  }
  // Merge stances split by a short lift (noise), then drop brief dips.
  std::vector<ContactInterval> merged;
  for (const ContactInterval& r : runs) {
    if (!merged.empty() && merged.back().end_seen && r.start_seen &&
        (r.start_frame - merged.back().lift_frame) / o.fps < o.min_swing_s) {
      merged.back().end_frame = r.end_frame;
      merged.back().lift_frame = r.lift_frame;
      merged.back().end_seen = r.end_seen;
    } else {
      merged.push_back(r);
    }
  }
  std::erase_if(merged, [&](const ContactInterval& r) {
    return r.start_seen && r.end_seen && (r.lift_frame - r.start_frame) / o.fps < o.min_contact_s;
  });
  return merged;
}

Result<std::vector<GaitEvent>> detect_gait_events(std::span<const double> right_clearance,
                                                  std::span<const double> left_clearance,
                                                  const GaitEventOptions& o,
                                                  std::span<const double> right_forward_speed,
                                                  std::span<const double> left_forward_speed) {
  if (!(o.fps > 0) || !(o.contact_threshold > 0) ||
      right_clearance.size() != left_clearance.size()) {
    return Status::error(StatusCode::kInvalidArgument,
                         "gait events need a frame rate, a contact threshold and equal series");
  }
  std::vector<GaitEvent> events;
  const std::span<const double> series[2] = {right_clearance, left_clearance};
  const std::span<const double> speed[2] = {right_forward_speed, left_forward_speed};
  for (int side = 0; side < 2; ++side) {
    for (const ContactInterval& r : find_contacts(series[side], o, speed[side])) {
      if (r.start_seen) {
        const double t = r.start_frame / o.fps + o.foot_strike_offset_s;
        events.push_back({static_cast<Side>(side), GaitEventType::kFootStrike, t, t * o.fps});
      }
      if (r.end_seen) {
        const double t = r.end_frame / o.fps + o.toe_off_offset_s;
        events.push_back({static_cast<Side>(side), GaitEventType::kToeOff, t, t * o.fps});
      }
    }
  }
  std::sort(events.begin(), events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  return events;
}

}  // namespace stridecam
