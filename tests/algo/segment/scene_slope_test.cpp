// The belt's slope from the empty scene's straight edges
// (belt_slope_from_scene.hpp): a gym drawn rolled by a known angle.
#include "algo/segment/belt_slope_from_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "algo/segment/segmenter.hpp"

namespace stridecam {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;
constexpr double kPi = 3.14159265358979;

// A textured wall, a floor below a skirting line, a treadmill deck (a dark
// bar 170 px long) and two posters, all in world coordinates turned by
// `roll_deg` about the image's centre, then blurred like the segmenter's
// smoothed background. Luma, row-major.
std::vector<std::uint8_t> rolled_gym(double roll_deg, std::uint32_t seed = 3) {
  const double c = std::cos(roll_deg * kPi / 180), s = std::sin(roll_deg * kPi / 180);
  std::mt19937 rng(seed);
  std::normal_distribution<double> grain(0.0, 2.0);
  std::vector<double> img(static_cast<std::size_t>(kWidth * kHeight));
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      // Back to the level world: turn the pixel by -roll about the centre.
      const double dx = x - 0.5 * kWidth, dy = y - 0.5 * kHeight;
      const double wx = c * dx + s * dy, wy = -s * dx + c * dy;
      double v = 150 + 6 * std::sin(wx * 0.07) * std::cos(wy * 0.05);  // the wall
      if (wy > 60) v = 95;                                             // the floor
      if (wx > -85 && wx < 85 && wy > 40 && wy < 52) v = 55;           // the deck
      if (wx > -130 && wx < -95 && wy > -60 && wy < -20) v = 200;      // a poster
      if (wx > 100 && wx < 120 && wy > -40 && wy < 30) v = 90;         // a door frame
      img[static_cast<std::size_t>(y * kWidth + x)] = v + grain(rng);
    }
  }
  std::vector<std::uint8_t> out(img.size());
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      double sum = 0;
      int n = 0;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
          const int xx = x + i, yy = y + j;
          if (xx < 0 || yy < 0 || xx >= kWidth || yy >= kHeight) continue;
          sum += img[static_cast<std::size_t>(yy * kWidth + xx)];
          ++n;
        }
      out[static_cast<std::size_t>(y * kWidth + x)] =
          static_cast<std::uint8_t>(std::lround(std::clamp(sum / n, 0.0, 255.0)));
    }
  }
  return out;
}

TEST(SceneSlope, FindsTheRollOfTheScenesLines) {
  SceneSlopeFinder finder;
  ASSERT_TRUE(finder.configure(kWidth, kHeight).is_ok());
  for (const double roll : {-6.0, -2.5, 0.0, 1.0, 4.0, 7.5}) {
    const std::vector<std::uint8_t> img = rolled_gym(roll);
    const std::optional<float> slope = finder.find({img.data(), kWidth, kHeight, kWidth});
    ASSERT_TRUE(slope.has_value()) << roll;
    // Within 0.15 degrees.
    EXPECT_NEAR(*slope, std::tan(roll * kPi / 180), 0.0027) << roll;
  }
}

TEST(SceneSlope, NoLongStraightEdgeNoSlope) {
  SceneSlopeFinder finder;
  ASSERT_TRUE(finder.configure(kWidth, kHeight).is_ok());
  std::mt19937 rng(5);
  std::normal_distribution<double> grain(0.0, 2.0);
  std::vector<std::uint8_t> plain(static_cast<std::size_t>(kWidth * kHeight));
  for (auto& p : plain)
    p = static_cast<std::uint8_t>(std::lround(120 + grain(rng)));
  EXPECT_FALSE(finder.find({plain.data(), kWidth, kHeight, kWidth}).has_value());
  // A short bar (a sixth of the width) and vertical edges only.
  std::vector<std::uint8_t> short_bar = plain;
  for (int y = 100; y < 106; ++y)
    for (int x = 100; x < 100 + kWidth / 6; ++x)
      short_bar[y * kWidth + x] = 40;
  for (int y = 20; y < 160; ++y)
    for (int x = 250; x < 256; ++x)
      short_bar[y * kWidth + x] = 220;
  EXPECT_FALSE(finder.find({short_bar.data(), kWidth, kHeight, kWidth}).has_value());
  // The wrong size.
  EXPECT_FALSE(finder.find({plain.data(), kWidth / 2, kHeight, kWidth}).has_value());
}

TEST(SceneSlope, RejectsSizesOutOfRange) {
  SceneSlopeFinder finder;
  EXPECT_FALSE(finder.configure(8, 180).is_ok());
  EXPECT_FALSE(finder.configure(320, 5000).is_ok());
}

// The segmenter measures it on the background it learns.
TEST(SceneSlope, TheSegmenterReportsTheBackgroundsSlope) {
  for (const double roll : {-4.0, 3.0}) {
    const std::vector<std::uint8_t> img = rolled_gym(roll, 11);
    Segmenter seg;
    ASSERT_TRUE(seg.configure(SegmenterConfig{}, kWidth, kHeight).is_ok());
    EXPECT_FALSE(seg.scene_belt_slope().has_value());  // nothing learnt yet
    ASSERT_TRUE(seg.set_background(ConstGrayView{img.data(), kWidth, kHeight, kWidth}).is_ok());
    ASSERT_TRUE(seg.scene_belt_slope().has_value()) << roll;
    EXPECT_NEAR(*seg.scene_belt_slope(), std::tan(roll * kPi / 180), 0.004) << roll;
  }
}

}  // namespace
}  // namespace stridecam
