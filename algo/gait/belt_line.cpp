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
  if (y.size() < 20) return std::nullopt;
  std::sort(y.begin(), y.end());
  // The deepest 20 %: inside stance for stance fractions down to ~25 %.
  const std::size_t begin = y.size() * 8 / 10;
  const std::span<const double> stance(y.data() + begin, y.size() - begin);
  BeltLine belt;
  belt.y_px = stance[stance.size() / 2];
  belt.spread_px = stance[stance.size() * 9 / 10] - stance[stance.size() / 10];
  return belt;
}

}  // namespace stridecam
