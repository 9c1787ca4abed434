#include "algo/gait/belt_line.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stridecam {
namespace {

// The deepest 20 %: inside stance for stance fractions down to ~25 %.
std::size_t deepest_fifth_begin(std::size_t n) {
  return n * 8 / 10;
}

}  // namespace

std::optional<BeltLine> find_belt_line(std::span<const double> lowest_foot_y_px) {
  std::vector<double> y;
  y.reserve(lowest_foot_y_px.size());
  for (double v : lowest_foot_y_px)
    if (std::isfinite(v)) y.push_back(v);
  if (y.size() < 20) return std::nullopt;
  std::sort(y.begin(), y.end());
  const std::size_t begin = deepest_fifth_begin(y.size());
  const std::span<const double> stance(y.data() + begin, y.size() - begin);
  BeltLine belt;
  belt.y_px = stance[stance.size() / 2];
  belt.spread_px = stance[stance.size() * 9 / 10] - stance[stance.size() / 10];
  return belt;
}

double belt_line_y_in_place(std::span<double> y) {
  const std::size_t begin = deepest_fifth_begin(y.size());
  const auto median = y.begin() + static_cast<std::ptrdiff_t>(begin + (y.size() - begin) / 2);
  std::nth_element(y.begin(), median, y.end());
  return *median;
}

}  // namespace stridecam
