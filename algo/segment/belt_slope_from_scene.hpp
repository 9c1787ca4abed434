// The camera's roll from the empty scene: the slope of its strongest
// near-horizontal straight edges. A treadmill's deck, the floor's edge
// against the wall, a skirting board: the lines a treadmill stands among run
// along the belt, and a camera rolled by a few degrees slants them all by the
// same angle in the image (a line along the camera's x axis stays level in
// the image however the camera is pitched; roll turns it). So the roll is
// known from the learnt background before the runner steps on, from edges
// hundreds of pixels long, where the tracked feet give it only over a
// stance's travel (belt_slope.hpp: 0.64 degrees off on dev, against 0.23).
//
// A Hough vote restricted to near-horizontal lines: every pixel at the
// centre of a vertical luma step of at least `min_step` (the column's largest
// step there, so a blurred edge votes once per column) votes its signed step
// for each slope within kMaxSceneSlope at the intercept its row gives. A
// line's score is its votes summed over a band of 2 px of intercepts (a
// slanted edge's rows step along it) and taken whole: one edge's steps agree
// in sign, while a level band through two slanted edges of opposite steps
// cancels. The slope is the best band's (ties to the level). Without a line
// of at least `min_length_fraction` of the image's width there is none.
// Dev set (the generator's rolls of -5.1 to +5.8 degrees, its treadmill,
// floor and gym objects all turned with the camera): every clip's found,
// 0.23 degrees off on average, 0.41 at worst.
// Image convention: y grows downwards; slope = dy/dx.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"

namespace stridecam {

inline constexpr float kMaxSceneSlope = 0.15F;      // about 8.5 degrees
inline constexpr float kSceneSlopeStep = 0.00125F;  // 0.07 degrees

class SceneSlopeFinder {
 public:
  // Sizes the vote; the only place this allocates.
  Status configure(int width_px, int height_px);
  // The slope of the strongest near-horizontal line of `luma` (configured size).
  std::optional<float> find(ConstGrayView luma, int min_step = 8,
                            float min_length_fraction = 0.25F);

 private:
  int width_ = 0;
  int height_ = 0;
  int intercepts_ = 0;  // intercept bins per slope (half-pixel bins)
  int slopes_ = 0;
  std::vector<std::int32_t> votes_;  // signed steps, slope-major
  std::vector<std::uint32_t> lengths_;
};

}  // namespace stridecam
