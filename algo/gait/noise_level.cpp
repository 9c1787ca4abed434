#include "algo/gait/noise_level.hpp"

#include <algorithm>
#include <cmath>

namespace stridecam {

double noise_sigma_from_second_differences(std::span<double> d2) {
  if (d2.empty()) return 0;
  const auto middle = d2.begin() + static_cast<std::ptrdiff_t>(d2.size() / 2);
  std::nth_element(d2.begin(), middle, d2.end());
  return 1.4826 * *middle / std::sqrt(6.0);
}

}  // namespace stridecam
