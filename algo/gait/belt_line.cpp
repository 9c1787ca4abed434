#include "algo/gait/belt_line.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stridecam {

std::optional<BeltLine> find_belt_line(std::span<const double> lowest_foot_y_px) {
  std::vector<double> y;
  y.reserve(lowest_foot_y_px.size());
  for (double v : lowest_foot_y_px)
    if (std::isfinite(v)) y.push_back(v);
  if (y.size() < kMinBeltSamples) return std::nullopt;
  std::sort(y.begin(), y.end());
  const std::size_t begin = deepest_fifth_begin(y.size());
  const std::span<const double> stance(y.data() + begin, y.size() - begin);
  BeltLine belt;
  belt.y_px = stance[stance.size() / 2];
  belt.spread_px = stance[stance.size() * 9 / 10] - stance[stance.size() / 10];
  return belt;
}

std::vector<double> rolling_belt_line(std::span<const double> y_px, std::size_t half_window,
                                      double fallback) {
  const std::size_t n = y_px.size();
  std::vector<double> level(n, fallback), window;
  window.reserve(2 * half_window + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i > half_window ? i - half_window : 0;
    const std::size_t b = std::min(n, i + half_window + 1);
    window.clear();
    for (std::size_t j = a; j < b; ++j)
      if (std::isfinite(y_px[j])) window.push_back(y_px[j]);
    if (window.size() >= kMinBeltSamples) level[i] = belt_line_y_in_place(window);
  }
  return level;
}

double belt_line_y_in_place(std::span<double> y) {
  const std::size_t begin = deepest_fifth_begin(y.size());
  const auto median = y.begin() + static_cast<std::ptrdiff_t>(begin + (y.size() - begin) / 2);
  std::nth_element(y.begin(), median, y.end());
  return *median;
}

}  // namespace stridecam
