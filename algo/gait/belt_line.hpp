// Where the belt is, from the feet alone: every stance puts the lowest point
// of the sole on the belt, and a runner spends about a third of each stride
// per foot in stance, so the deepest fifth of all foot samples lies on it.
// Image convention: y grows downwards (pixels).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace stridecam {

// Fewer samples than this say nothing about the belt.
inline constexpr std::size_t kMinBeltSamples = 20;

// Where the deepest 20 % of n sorted samples begin: inside stance for stance
// fractions down to ~25 %.
inline std::size_t deepest_fifth_begin(std::size_t n) {
  return n * 8 / 10;
}

struct BeltLine {
  double y_px = 0;       // belt surface
  double spread_px = 0;  // robust spread of the stance samples (noise level)
};

// lowest_foot_y_px: per frame and foot, the largest y of heel and toe; NaN
// where untracked. Empty when there are too few samples to say.
std::optional<BeltLine> find_belt_line(std::span<const double> lowest_foot_y_px);

// Per frame, the belt line of one foot point's samples within +-half_window
// frames, so a level that drifts (light changing how much of the sole the
// segmentation keeps) is followed; `fallback` where there are too few. Each
// foot has its own: seen from the side, the far foot lands on the belt
// further from the camera, so a camera above the belt sees it land higher
// in the image (10 px at 320x240 in the generator's scenes).
std::vector<double> rolling_belt_line(std::span<const double> y_px, std::size_t half_window,
                                      double fallback);

// The belt line's y from finite samples, reordering them in place (no
// allocation: the live detector's rolling levels). Needs a non-empty span.
double belt_line_y_in_place(std::span<double> finite_y_px);

}  // namespace stridecam
