#include "algo/gait/belt_slope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "algo/gait/belt_line.hpp"

namespace stridecam {
namespace {

// The density's histogram: bins of a quarter sigma, a Gaussian kernel of +-3 sigma.
constexpr int kBinsPerSigma = 4;
constexpr int kKernelHalfWidth = 3 * kBinsPerSigma;

std::array<double, 2 * kKernelHalfWidth + 1> gaussian_kernel() {
  std::array<double, 2 * kKernelHalfWidth + 1> k{};
  for (int i = -kKernelHalfWidth; i <= kKernelHalfWidth; ++i) {
    const double u = static_cast<double>(i) / kBinsPerSigma;
    k[static_cast<std::size_t>(i + kKernelHalfWidth)] = std::exp(-0.5 * u * u);
  }
  return k;
}

// The highest density of y - slope * x over one track's n finite samples, per
// sample: the share of them that one level holds. NaN when the track has too
// few samples or never moves (no slope to see).
double peak_density(const SolePointTrack& t, double slope, double sigma_px,
                    std::span<double> bins) {
  const std::size_t size = std::min(t.x_px.size(), t.y_px.size());
  double lo = INFINITY, hi = -INFINITY, x_lo = INFINITY, x_hi = -INFINITY;
  std::size_t n = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const double x = t.x_px[i], r = t.y_px[i] - slope * x;
    if (!std::isfinite(r)) continue;
    ++n;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    x_lo = std::min(x_lo, x);
    x_hi = std::max(x_hi, x);
  }
  if (n < kMinBeltSamples || x_hi - x_lo < sigma_px) return kNaNDensity;
  const std::size_t room = bins.size() - 2 * kKernelHalfWidth - 1;
  const double bin = std::max(sigma_px / kBinsPerSigma, (hi - lo) / static_cast<double>(room));
  const double sharpness = sigma_px / kBinsPerSigma / bin;  // < 1 where the bins were widened
  const auto used = static_cast<std::size_t>((hi - lo) / bin) + 1;
  std::fill(bins.begin(), bins.begin() + static_cast<std::ptrdiff_t>(used + 2 * kKernelHalfWidth),
            0.0);
  for (std::size_t i = 0; i < size; ++i) {
    const double r = t.y_px[i] - slope * t.x_px[i];
    if (std::isfinite(r)) bins[static_cast<std::size_t>((r - lo) / bin) + kKernelHalfWidth] += 1;
  }
  static const auto kernel = gaussian_kernel();
  double peak = 0;
  for (std::size_t c = kKernelHalfWidth; c < used + kKernelHalfWidth; ++c) {
    double d = 0;
    for (std::size_t k = 0; k < kernel.size(); ++k)
      d += kernel[k] * bins[c + k - kKernelHalfWidth];
    peak = std::max(peak, d);
  }
  return peak * std::min(1.0, sharpness) / static_cast<double>(n);
}

}  // namespace

double belt_slope_density(std::span<const SolePointTrack> tracks, double slope, double sigma_px,
                          std::span<double> bins) {
  if (!(sigma_px > 0) || bins.size() < kBeltSlopeBins) return kNaNDensity;
  double sum = 0;
  bool any = false;
  for (const SolePointTrack& t : tracks) {
    const double d = peak_density(t, slope, sigma_px, bins);
    if (std::isnan(d)) continue;
    sum += d;
    any = true;
  }
  return any ? sum : kNaNDensity;
}

double best_belt_slope_on_grid(std::span<const SolePointTrack> tracks, double lo, double hi,
                               double step, double sigma_px, std::span<double> bins) {
  double best = 0, best_score = -INFINITY;
  const int n = static_cast<int>(std::lround((hi - lo) / step));
  for (int k = 0; k <= n; ++k) {
    const double b = lo + step * k;
    const double score = belt_slope_density(tracks, b, sigma_px, bins) - 1e-9 * std::abs(b);
    if (score > best_score) {  // ties go to the level; NaN never wins
      best_score = score;
      best = b;
    }
  }
  return best;
}

std::optional<BeltSlope> find_belt_slope(std::span<const SolePointTrack> tracks, double sigma_px,
                                         double max_abs_slope) {
  std::vector<double> bins(kBeltSlopeBins);
  if (std::isnan(belt_slope_density(tracks, 0.0, sigma_px, bins))) return std::nullopt;
  const double coarse = best_belt_slope_on_grid(tracks, -max_abs_slope, max_abs_slope,
                                                kBeltSlopeCoarseStep, sigma_px, bins);
  const double lo = std::max(-max_abs_slope, coarse - kBeltSlopeCoarseStep);
  const double hi = std::min(max_abs_slope, coarse + kBeltSlopeCoarseStep);
  BeltSlope out;
  out.dy_per_dx = best_belt_slope_on_grid(tracks, lo, hi, kBeltSlopeFineStep, sigma_px, bins);
  out.density = belt_slope_density(tracks, out.dy_per_dx, sigma_px, bins);
  out.level_density = belt_slope_density(tracks, 0.0, sigma_px, bins);
  return out;
}

}  // namespace stridecam
