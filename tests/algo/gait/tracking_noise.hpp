// Tracker-like corruption of a truth angle series, until real tracking output
// exists to measure on: Gaussian jitter (the swarm's per-frame spread), rare
// gross errors (a limb snapped to the wrong silhouette edge) and short
// dropouts (frames without a fit). Parameters are stated where used.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace stridecam::testing {

struct TrackingNoise {
  double sigma_deg = 2.5;
  double outlier_rate = 0.02;
  double outlier_sigma_deg = 10;
  double dropout_rate = 0.01;  // starts of 1..5-frame dropouts
  unsigned seed = 1;
};

inline void corrupt(const std::vector<double>& truth, const TrackingNoise& n,
                    std::vector<double>& values, std::vector<std::uint8_t>& valid) {
  std::mt19937 rng(n.seed);
  std::normal_distribution<double> jitter(0, n.sigma_deg), gross(0, n.outlier_sigma_deg);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> dropout_len(1, 5);
  values.resize(truth.size());
  valid.assign(truth.size(), 1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    values[i] = truth[i] + jitter(rng) + (u(rng) < n.outlier_rate ? gross(rng) : 0.0);
    if (u(rng) < n.dropout_rate) {
      const int len = dropout_len(rng);
      for (int k = 0; k < len && i + static_cast<std::size_t>(k) < truth.size(); ++k)
        valid[i + static_cast<std::size_t>(k)] = 0;
    }
  }
}

}  // namespace stridecam::testing
