#include "algo/gait/belt_speed.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stridecam {

std::optional<double> stance_foot_velocity_px_per_s(std::span<const double> foot_x_px,
                                                    std::span<const ContactInterval> contacts,
                                                    double fps) {
  std::vector<double> slopes;
  for (const ContactInterval& c : contacts) {
    const double len = c.end_frame - c.start_frame;
    const auto first = static_cast<std::ptrdiff_t>(std::ceil(c.start_frame + 0.2 * len));
    const auto last = static_cast<std::ptrdiff_t>(std::floor(c.end_frame - 0.2 * len));
    if (last - first < 3 || first < 0 || last >= static_cast<std::ptrdiff_t>(foot_x_px.size()))
      continue;
    double st = 0, sx = 0, stt = 0, stx = 0;
    int n = 0;
    for (std::ptrdiff_t f = first; f <= last; ++f) {
      const double x = foot_x_px[static_cast<std::size_t>(f)];
      if (!std::isfinite(x)) continue;
      const double t = static_cast<double>(f) / fps;
      st += t;
      sx += x;
      stt += t * t;
      stx += t * x;
      ++n;
    }
    if (n < 4) continue;
    const double den = n * stt - st * st;
    if (den <= 0) continue;
    slopes.push_back((n * stx - st * sx) / den);
  }
  if (slopes.empty()) return std::nullopt;
  std::sort(slopes.begin(), slopes.end());
  const std::size_t m = slopes.size();
  return m % 2 ? slopes[m / 2] : 0.5 * (slopes[m / 2 - 1] + slopes[m / 2]);
}

double px_per_m_from_leg_length(double median_leg_length_px, double subject_height_m) {
  return median_leg_length_px / (kLegLengthPerHeight * subject_height_m);
}

bool looks_like_treadmill(std::span<const double> hip_x_px, double leg_length_px,
                          double max_travel_legs) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : hip_x_px) {
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (!(hi >= lo)) return true;
  return hi - lo <= max_travel_legs * leg_length_px;
}

}  // namespace stridecam
