// The segmenter's colour and encoder-noise handling on small synthetic
// frames: a runner whose luma matches the wall but whose colour does not,
// and blotches like an encoder's that appear only once the runner moves.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "algo/segment/segmenter.hpp"
#include "tests/algo/segment/synthetic_scene.hpp"

namespace stridecam {
namespace {

using testing::f1_score;
using testing::SceneOptions;
using testing::SyntheticScene;

constexpr int kW = 320, kH = 240, kLearningFrames = 30;

// A flat wall of luma 120 (noise sigma 1.5) with neutral chroma; the runner
// (the synthetic scene's figure) has the wall's luma and a blue-ish colour.
// `blotches`: after learning, 4 % of 8x8 blocks each frame are offset by
// +-7 luma levels, like an encoder's residue.
class ColourScene {
 public:
  ColourScene() : shape_(kW, kH), y_(kW * kH), u_(kW * kH / 4), v_(kW * kH / 4) {
    options_.width = kW;
    options_.height = kH;
  }
  ConstYuvView render(int t, bool runner, bool blotches, int runner_luma_offset) {
    options_.runner_visible = runner;
    options_.leg_phase_rad = 0.1F * static_cast<float>(t);
    options_.runner_x = 160.0F + 3.0F * std::sin(0.05F * static_cast<float>(t));
    shape_.render(options_);
    const ConstGrayView truth = shape_.truth();
    std::normal_distribution<float> noise(0.0F, 1.5F);
    std::uniform_int_distribution<int> pct(0, 99), sign(0, 1);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const float runner_offset = truth.at(x, y) ? static_cast<float>(runner_luma_offset) : 0.0F;
        y_[y * kW + x] =
            static_cast<std::uint8_t>(std::lround(120.0F + runner_offset + noise(rng_)));
      }
    if (blotches) {
      for (int by = 0; by < kH / 8; ++by)
        for (int bx = 0; bx < kW / 8; ++bx) {
          if (pct(rng_) >= 4) continue;
          const int offset = sign(rng_) ? 7 : -7;
          for (int y = by * 8; y < by * 8 + 8; ++y)
            for (int x = bx * 8; x < bx * 8 + 8; ++x)
              y_[y * kW + x] = static_cast<std::uint8_t>(y_[y * kW + x] + offset);
        }
    }
    for (int y = 0; y < kH / 2; ++y)
      for (int x = 0; x < kW / 2; ++x) {
        const bool on = truth.at(2 * x, 2 * y) || truth.at(2 * x + 1, 2 * y) ||
                        truth.at(2 * x, 2 * y + 1) || truth.at(2 * x + 1, 2 * y + 1);
        u_[y * kW / 2 + x] = static_cast<std::uint8_t>(on ? 150 : 128);
        v_[y * kW / 2 + x] = static_cast<std::uint8_t>(on ? 112 : 128);
      }
    return {{y_.data(), kW, kH, kW},
            {u_.data(), kW / 2, kH / 2, kW / 2},
            {v_.data(), kW / 2, kH / 2, kW / 2}};
  }
  ConstGrayView truth() const { return shape_.truth(); }

 private:
  SyntheticScene shape_;
  SceneOptions options_;
  std::mt19937 rng_{5};
  std::vector<std::uint8_t> y_, u_, v_;
};

// Mean F1 over 30 running frames after 10 to settle. `colour`: feed the
// chroma planes (else the luma alone).
double run_f1(const SegmenterConfig& config, bool colour, bool blotches, int runner_luma_offset) {
  ColourScene scene;
  Segmenter seg;
  if (!seg.configure(config, kW, kH).is_ok()) return -1.0;
  for (int i = 0; i < kLearningFrames; ++i) {
    const ConstYuvView f = scene.render(i, false, false, runner_luma_offset);
    if (!seg.process(colour ? f : ConstYuvView(f.y)).is_ok()) return -1.0;
  }
  double sum = 0.0;
  for (int t = 0; t < 40; ++t) {
    const ConstYuvView f = scene.render(t, true, blotches, runner_luma_offset);
    auto r = seg.process(colour ? f : ConstYuvView(f.y));
    if (!r.is_ok()) return -1.0;
    if (t >= 10) sum += f1_score(r->silhouette, scene.truth()) / 30.0;  // processed at 320x240
  }
  return sum;
}

SegmenterConfig config() {
  SegmenterConfig c;
  c.learning_frames = kLearningFrames;
  c.texture_cue = false;  // a flat wall: colour alone must find the runner
  return c;
}

TEST(SegmenterColour, FindsARunnerWhoseLumaMatchesTheWallByColour) {
  const double with_colour = run_f1(config(), true, false, 0);
  const double luma_only = run_f1(config(), false, false, 0);
  EXPECT_GT(with_colour, 0.85) << "luma only " << luma_only;
  EXPECT_LT(luma_only, 0.3);
}

TEST(SegmenterColour, ColourIsIgnoredWhenTurnedOff) {
  SegmenterConfig c = config();
  c.use_chroma = false;
  EXPECT_LT(run_f1(c, true, false, 0), 0.3);
}

TEST(SegmenterNoise, EncoderBlotchesAfterLearningAreNotTheRunner) {
  // A bright runner (luma +60) among blotches the empty scene never showed.
  SegmenterConfig off = config();
  off.noise_floor_per_level = 0.0F;
  const double with_floor = run_f1(config(), false, true, 60);
  const double without = run_f1(off, false, true, 60);
  EXPECT_GT(with_floor, 0.9) << "without the floor " << without;
  EXPECT_GT(with_floor, without + 0.05);
}

}  // namespace
}  // namespace stridecam
