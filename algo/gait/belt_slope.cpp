#include "algo/gait/belt_slope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "algo/gait/belt_line.hpp"

namespace stridecam {
namespace {

constexpr double kCoarseStep = 0.0025;  // 0.14 degrees
constexpr double kFineStep = 0.0005;
// The density's histogram: bins of a quarter sigma, a Gaussian kernel of +-3 sigma.
constexpr int kBinsPerSigma = 4;
constexpr int kKernelHalfWidth = 3 * kBinsPerSigma;

struct Samples {
  std::vector<double> x, y;
};

std::array<double, 2 * kKernelHalfWidth + 1> gaussian_kernel() {
  std::array<double, 2 * kKernelHalfWidth + 1> k{};
  for (int i = -kKernelHalfWidth; i <= kKernelHalfWidth; ++i) {
    const double u = static_cast<double>(i) / kBinsPerSigma;
    k[static_cast<std::size_t>(i + kKernelHalfWidth)] = std::exp(-0.5 * u * u);
  }
  return k;
}

// The highest density of y - slope * x (a Gaussian kernel of sigma_px, on a
// histogram), per sample: the share of the samples that one level holds.
double peak_density(const Samples& s, double slope, double sigma_px, std::vector<double>& bins) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double r = s.y[i] - slope * s.x[i];
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  const double bin = sigma_px / kBinsPerSigma;
  const auto n = static_cast<std::size_t>((hi - lo) / bin) + 1;
  bins.assign(n + 2 * kKernelHalfWidth, 0.0);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double r = s.y[i] - slope * s.x[i];
    bins[static_cast<std::size_t>((r - lo) / bin) + kKernelHalfWidth] += 1;
  }
  static const auto kernel = gaussian_kernel();
  double peak = 0;
  for (std::size_t c = kKernelHalfWidth; c < n + kKernelHalfWidth; ++c) {
    double d = 0;
    for (std::size_t k = 0; k < kernel.size(); ++k)
      d += kernel[k] * bins[c + k - kKernelHalfWidth];
    peak = std::max(peak, d);
  }
  return peak / static_cast<double>(s.x.size());
}

double total_density(const std::vector<Samples>& tracks, double slope, double sigma_px,
                     std::vector<double>& bins) {
  double sum = 0;
  for (const Samples& s : tracks)
    sum += peak_density(s, slope, sigma_px, bins);
  return sum;
}

// The slope of the highest summed density on a grid over [lo, hi]; ties go
// to the level.
double best_on_grid(const std::vector<Samples>& tracks, double lo, double hi, double step,
                    double sigma_px, std::vector<double>& bins) {
  double best = 0, best_score = -INFINITY;
  const int n = static_cast<int>(std::lround((hi - lo) / step));
  for (int k = 0; k <= n; ++k) {
    const double b = lo + step * k;
    const double score = total_density(tracks, b, sigma_px, bins) - 1e-9 * std::abs(b);
    if (score > best_score) {
      best_score = score;
      best = b;
    }
  }
  return best;
}

}  // namespace

std::optional<BeltSlope> find_belt_slope(std::span<const SolePointTrack> tracks, double sigma_px,
                                         double max_abs_slope) {
  if (!(sigma_px > 0)) return std::nullopt;
  std::vector<Samples> usable;
  for (const SolePointTrack& t : tracks) {
    Samples s;
    for (std::size_t i = 0; i < std::min(t.x_px.size(), t.y_px.size()); ++i) {
      if (!std::isfinite(t.x_px[i]) || !std::isfinite(t.y_px[i])) continue;
      s.x.push_back(t.x_px[i]);
      s.y.push_back(t.y_px[i]);
    }
    if (s.x.size() < kMinBeltSamples) continue;
    const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
    if (*hi - *lo < sigma_px) continue;  // a foot that never moves shows no slope
    usable.push_back(std::move(s));
  }
  if (usable.empty()) return std::nullopt;
  std::vector<double> bins;
  const double coarse =
      best_on_grid(usable, -max_abs_slope, max_abs_slope, kCoarseStep, sigma_px, bins);
  const double lo = std::max(-max_abs_slope, coarse - kCoarseStep);
  const double hi = std::min(max_abs_slope, coarse + kCoarseStep);
  BeltSlope out;
  out.dy_per_dx = best_on_grid(usable, lo, hi, kFineStep, sigma_px, bins);
  out.density = total_density(usable, out.dy_per_dx, sigma_px, bins);
  out.level_density = total_density(usable, 0.0, sigma_px, bins);
  return out;
}

}  // namespace stridecam
