// The belt's slope in the image, from the feet. A camera clipped beside a
// treadmill is seldom level: rolled by a few degrees, the belt runs at a
// slant across the image, and a stance foot carried back along it rises or
// sinks in the image by the roll times its travel (0.8 m of belt in one
// stance at 3.5 m/s: 7 cm at 5 degrees, five times the contact threshold).
// Measured from a level line, such a foot leaves the belt early or late.
//
// Every stance puts a sole point on the belt, so in the right slope the
// stance samples of each sole point collapse onto one level, and in any
// other they spread along the stance's travel. The slope is the one at which
// one level holds the most samples: the highest peak of the density of
// y - slope * x (a Gaussian kernel of sigma_px), summed over the sole points.
// A peak, not a spread: a tracked foot's outliers (a leg mislabelled for a
// while, a bad fit) do not move it. On the dev set's tracked feet a sigma of
// 0.02-0.03 foot lengths found the generator's roll within 0.65 degrees on
// average (1.9 at worst); the deepest fifth's spread missed by up to 7.8.
// Image convention: y grows downwards (pixels); slope = dy/dx.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>

namespace stridecam {

// One sole point's track: x and y per frame, NaN where untracked.
struct SolePointTrack {
  std::span<const double> x_px, y_px;
};

// The steepest belt searched for: about 8.5 degrees of camera roll.
inline constexpr double kMaxBeltSlope = 0.15;

// The density's kernel, in foot lengths (docs/experiments.md, 2026-12-25).
inline constexpr double kBeltSlopeSigmaPerFootLength = 0.025;

struct BeltSlope {
  double dy_per_dx = 0;      // the belt's row grows by this per pixel of x
  double density = 0;        // the summed peak share of the samples at that slope
  double level_density = 0;  // ... and at slope 0, for comparison
};

// The search: every kBeltSlopeCoarseStep over +-max_abs_slope, then every
// kBeltSlopeFineStep within a coarse step of the best.
inline constexpr double kBeltSlopeCoarseStep = 0.0025;  // 0.14 degrees
inline constexpr double kBeltSlopeFineStep = 0.0005;
// The histogram's size (bins widen for a wider spread of rows).
inline constexpr std::size_t kBeltSlopeBins = 4096;
inline constexpr double kNaNDensity = std::numeric_limits<double>::quiet_NaN();

// Empty when sigma_px is not positive or no track has enough finite samples
// (belt_line.hpp's minimum) spread over more than sigma_px of the image.
// Allocates its histogram (offline use).
std::optional<BeltSlope> find_belt_slope(std::span<const SolePointTrack> tracks, double sigma_px,
                                         double max_abs_slope = kMaxBeltSlope);

// The pieces, allocation-free for the live detector, which spreads one search
// over several statistics updates. `bins` holds at least kBeltSlopeBins.
// The summed peak density at one slope (NaN when no track is usable).
double belt_slope_density(std::span<const SolePointTrack> tracks, double slope, double sigma_px,
                          std::span<double> bins);
// The slope of the highest density every `step` over [lo, hi]; ties go to the level.
double best_belt_slope_on_grid(std::span<const SolePointTrack> tracks, double lo, double hi,
                               double step, double sigma_px, std::span<double> bins);

}  // namespace stridecam
