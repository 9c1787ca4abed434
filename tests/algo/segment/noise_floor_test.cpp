#include "algo/segment/noise_floor.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "algo/segment/background_model.hpp"

namespace stridecam {
namespace {

// The marks as the rule states them, sample by sample over the whole frame.
std::vector<std::uint8_t> marks_by_rule(const std::vector<std::uint8_t>& gate,
                                        const std::vector<std::uint8_t>& silhouette, int w, int h) {
  const int c = BlockNoise::kClearancePx;
  std::vector<std::uint8_t> out;
  for (int y = 0; y < h; y += BlockNoise::kSampleRows) {
    for (int x = 0; x < w; x += BlockNoise::kSampleColumns) {
      bool clear = gate[y * w + x] == kGateOpen;
      if (!clear && x >= c && y >= c && x + c < w && y + c < h) {
        clear = true;
        for (const int i :
             {y * w + x, y * w + x - c, y * w + x + c, (y - c) * w + x, (y + c) * w + x})
          clear = clear && silhouette[i] == 0;
      }
      out.push_back(clear ? 1 : 0);
    }
  }
  return out;
}

// Only the box the gate can be closed in is looked at; outside it every
// sample is background, as the rule says for an open gate.
TEST(BlockNoise, MarksInsideTheClosableBoxEqualTheRuleOverTheWholeFrame) {
  const int w = 90, h = 47;
  BlockNoise noise;
  ASSERT_TRUE(noise.configure(w, h, 2.0F, 0, 40, 120.0F).is_ok());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int x0 = static_cast<int>(rng() % 60), y0 = static_cast<int>(rng() % 30);
    const int x1 = x0 + 1 + static_cast<int>(rng() % static_cast<unsigned>(w - x0));
    const int y1 = y0 + 1 + static_cast<int>(rng() % static_cast<unsigned>(h - y0));
    std::vector<std::uint8_t> gate(w * h, kGateOpen), silhouette(w * h, 0);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        gate[y * w + x] =
            rng() % 3 == 0 ? kGateOpen : (rng() % 2 ? kGateFrozen : kGateIfBackground);
        silhouette[y * w + x] = rng() % 4 == 0 ? 255 : 0;
      }
    noise.mark_samples(gate.data(), silhouette.data(), {x0, y0, x1, y1});
    const std::vector<std::uint8_t> marks(noise.samples().begin(), noise.samples().end());
    ASSERT_EQ(marks, marks_by_rule(gate, silhouette, w, h))
        << "box " << x0 << "," << y0 << " - " << x1 << "," << y1;
  }
}

// A shoe the silhouette missed, found by the model (contrast 30) in a scene
// whose other differences are 0-4: as background samples it lifts its
// block's floor above itself; kept out by a disc round the tracked foot, it
// does not.
TEST(BlockNoise, AKeepOutDiscStopsAMissedShoeFromRaisingItsOwnFloor) {
  const int w = 64, h = 32;
  const int shoe_x0 = 20, shoe_x1 = 30, shoe_y0 = 4, shoe_y1 = 10;
  std::vector<std::uint8_t> gate(w * h, kGateIfBackground), silhouette(w * h, 0), contrast(w * h);
  for (int i = 0; i < w * h; ++i)
    contrast[i] = static_cast<std::uint8_t>((i * 7 + i / w * 13) % 5);
  for (int y = shoe_y0; y < shoe_y1; ++y)
    for (int x = shoe_x0; x < shoe_x1; ++x)
      contrast[y * w + x] = 30;
  const BlockNoise::KeepOut foot{25.0F, 7.0F, 7.0F};
  const auto shoe_floor = [&](std::span<const BlockNoise::KeepOut> keep_out) {
    BlockNoise noise;
    EXPECT_TRUE(noise.configure(w, h, 2.0F, 0, 40, 120.0F).is_ok());
    for (int frame = 0; frame < 60; ++frame) {
      noise.mark_samples(gate.data(), silhouette.data(), {0, 0, w, h}, keep_out);
      noise.update(contrast.data(), noise, true);
    }
    for (int y = 0; y < h; y += BlockNoise::kSampleRows)
      for (int x = 0; x < w; x += BlockNoise::kSampleColumns) {
        const std::size_t g = static_cast<std::size_t>(y / BlockNoise::kSampleRows) *
                                  (w / BlockNoise::kSampleColumns) +
                              x / BlockNoise::kSampleColumns;
        const float dx = static_cast<float>(x) - foot.x, dy = static_cast<float>(y) - foot.y;
        if (!keep_out.empty() && dx * dx + dy * dy <= foot.radius * foot.radius)
          EXPECT_EQ(noise.samples()[g], 0) << x << "," << y;
      }
    std::vector<std::uint8_t> floor(w);
    noise.floor_row(shoe_y0, floor.data());
    return static_cast<int>(floor[shoe_x0]);
  };
  EXPECT_GT(shoe_floor({}), 30);
  const BlockNoise::KeepOut feet[] = {foot};
  EXPECT_LT(shoe_floor(feet), 30);
}

}  // namespace
}  // namespace stridecam
