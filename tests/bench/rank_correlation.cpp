#include "tests/bench/rank_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace stridecam::bench {
namespace {

std::vector<double> ranks(std::span<const float> v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return v[i] < v[j]; });
  std::vector<double> r(v.size());
  for (std::size_t k = 0; k < order.size();) {
    std::size_t end = k + 1;
    while (end < order.size() && v[order[end]] == v[order[k]])
      ++end;
    const double mean_rank = 0.5 * static_cast<double>(k + end - 1);
    for (std::size_t i = k; i < end; ++i)
      r[order[i]] = mean_rank;
    k = end;
  }
  return r;
}

}  // namespace

double spearman_rho(std::span<const float> a, std::span<const float> b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  const std::vector<double> ra = ranks(a.first(n));
  const std::vector<double> rb = ranks(b.first(n));
  const double mean = 0.5 * static_cast<double>(n - 1);
  double cov = 0, va = 0, vb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    cov += (ra[i] - mean) * (rb[i] - mean);
    va += (ra[i] - mean) * (ra[i] - mean);
    vb += (rb[i] - mean) * (rb[i] - mean);
  }
  return va > 0 && vb > 0 ? cov / std::sqrt(va * vb) : 0;
}

}  // namespace stridecam::bench
