#include "algo/segment/background_model.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace stridecam {
namespace {

class BackgroundModelTest : public ::testing::Test {
 protected:
  static constexpr int kW = 40, kH = 8;
  void SetUp() override {
    ASSERT_TRUE(model_.configure(config_, kW, kH).is_ok());
    frame_.assign(kW * kH, 100);
    gate_.assign(kW * kH, kGateOpen);
    fg_.assign(kW * kH, 0);
    contrast_.assign(kW * kH, 0);
  }
  void learn_constant(int value, int frames, int noise = 0) {
    std::mt19937 rng(3);
    model_.begin_learning();
    for (int f = 0; f < frames; ++f) {
      for (auto& p : frame_)
        p = static_cast<std::uint8_t>(
            value + (noise ? static_cast<int>(rng() % (2 * noise + 1)) - noise : 0));
      model_.accumulate({frame_.data(), kW, kH, kW});
    }
    model_.finish_learning();
  }
  void step(int value) {
    std::fill(frame_.begin(), frame_.end(), static_cast<std::uint8_t>(value));
    model_.classify_and_update(frame_.data(), gate_.data(), fg_.data(), contrast_.data(),
                               shadow_rows_ ? ShadowRows{0, 0, kH} : ShadowRows{kH, kH, kH});
  }
  int foreground_count() const {
    int n = 0;
    for (auto v : fg_)
      n += v != 0;
    return n;
  }

  SegmenterConfig config_;
  BackgroundModel model_;
  std::vector<std::uint8_t> frame_, gate_, fg_, contrast_;
  bool shadow_rows_ = false;  // run the shadow test on every row
};

TEST_F(BackgroundModelTest, LearningEstimatesTheMeanExactly) {
  learn_constant(100, 10);
  EXPECT_EQ(model_.mean0()[0], 100 * 128);
  step(100);
  EXPECT_EQ(foreground_count(), 0);
}

TEST_F(BackgroundModelTest, BrighterObjectIsForegroundAndDarkerByAShadowRatioIsNot) {
  learn_constant(100, 10);
  step(160);
  EXPECT_EQ(foreground_count(), kW * kH);
  learn_constant(100, 10);
  step(75);  // ratio 0.75, but outside the shadow zone: an object
  EXPECT_EQ(foreground_count(), kW * kH);
  shadow_rows_ = true;
  learn_constant(100, 10);
  step(75);  // ratio 0.75 in the shadow zone: a shadow
  EXPECT_EQ(foreground_count(), 0);
  learn_constant(100, 10);
  step(30);  // ratio 0.3: too dark for a shadow, an object
  EXPECT_EQ(foreground_count(), kW * kH);
}

TEST_F(BackgroundModelTest, RimRowsTakeOnlyTheSoftShadowForShadow) {
  config_.shadow_rim_ratio_min = 0.85F;
  ASSERT_TRUE(model_.configure(config_, kW, kH).is_ok());
  // Rows 0-1: no test, 2-3: the rim, 4-7: the band.
  const auto foreground_rows = [&](int value) {
    learn_constant(100, 10);
    std::fill(frame_.begin(), frame_.end(), static_cast<std::uint8_t>(value));
    model_.classify_and_update(frame_.data(), gate_.data(), fg_.data(), contrast_.data(),
                               ShadowRows{2, 4, kH});
    std::vector<int> rows;
    for (int y = 0; y < kH; ++y)
      if (fg_[static_cast<std::size_t>(y * kW)] != 0) rows.push_back(y);
    return rows;
  };
  EXPECT_EQ(foreground_rows(90), (std::vector<int>{0, 1}));  // a soft rim: shadow from row 2
  // A sole 0.6 as bright as the wall: an object in the rim, a shadow in the band.
  EXPECT_EQ(foreground_rows(60), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(foreground_rows(30), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST_F(BackgroundModelTest, AFrozenGateNeverAbsorbsAStationaryObject) {
  learn_constant(100, 10);
  std::fill(gate_.begin(), gate_.end(), kGateFrozen);
  for (int i = 0; i < 5000; ++i)
    step(160);
  EXPECT_EQ(foreground_count(), kW * kH);
  EXPECT_EQ(model_.mean0()[0], 100 * 128);
}

TEST_F(BackgroundModelTest, AnOpenGateAbsorbsAStationaryObjectEventually) {
  learn_constant(100, 10);
  for (int i = 0; i < 2000; ++i)
    step(160);
  EXPECT_EQ(foreground_count(), 0);  // a new component took over: the scene changed
}

TEST_F(BackgroundModelTest, BackgroundOnlyGateFollowsSlowLightButNotObjects) {
  learn_constant(100, 10, 2);
  std::fill(gate_.begin(), gate_.end(), kGateIfBackground);
  // 100 -> 130 over 6000 frames: slow enough to track at rate 2^-9.
  for (int i = 0; i <= 6000; ++i)
    step(100 + i / 200);
  EXPECT_EQ(foreground_count(), 0);
  EXPECT_NEAR(model_.mean0()[0] / 128.0, 130.0, 2.0);
  for (int i = 0; i < 3000; ++i)
    step(200);  // an object: never taught
  EXPECT_EQ(foreground_count(), kW * kH);
}

TEST_F(BackgroundModelTest, SingleImageGivesAUsableModel) {
  std::fill(frame_.begin(), frame_.end(), 90);
  model_.learn_from_single_image({frame_.data(), kW, kH, kW});
  step(92);
  EXPECT_EQ(foreground_count(), 0);
  step(150);
  EXPECT_EQ(foreground_count(), kW * kH);
}

// Nine samples of a clip a runner passes through: pixel 0 is covered in
// four of them, pixel 1 flickers by +-10 levels, the rest stays at 100.
TEST_F(BackgroundModelTest, SamplesGiveEachPixelItsMedianAndSpread) {
  constexpr int kSamples = 9;
  const std::size_t plane = kW * kH;
  std::vector<std::uint8_t> samples(plane * kSamples, 100);
  for (int k = 0; k < kSamples; ++k) {
    if (k % 2 == 1) samples[k * plane + 0] = 220;  // the runner, in 4 of 9
    samples[k * plane + 1] = static_cast<std::uint8_t>(k % 2 == 0 ? 90 : 110);
  }
  model_.learn_from_samples(samples, kSamples);
  EXPECT_EQ(model_.learned_frames(), kSamples);
  EXPECT_EQ(model_.mean0()[0], 100 * 128);  // not pulled towards the runner
  EXPECT_EQ(model_.mean0()[1], 90 * 128);   // five 90s, four 110s
  // Pixel 1's deviations: five 0s, four 20s, median 0: the floor. Pixel 0
  // likewise. A pixel whose every sample deviates has a wider limit:
  const std::int16_t floor = model_.limit0()[2];
  EXPECT_EQ(floor, 2 * model_.params().limit_min_q7);
  EXPECT_EQ(model_.limit0()[0], floor);
  // Every sample 6 levels off a median of 100: the limit is 2.5 x 1.4826 x 6.
  for (int k = 0; k < kSamples; ++k)
    samples[k * plane + 3] = static_cast<std::uint8_t>(k == 4 ? 100 : (k % 2 == 0 ? 94 : 106));
  model_.learn_from_samples(samples, kSamples);
  EXPECT_EQ(model_.mean0()[3], 100 * 128);
  EXPECT_NEAR(model_.limit0()[3], 2.5 * 1.4826 * 6 * 128, 2);
  step(100);
  EXPECT_EQ(fg_[0], 0);
  EXPECT_EQ(fg_[1], 0xFF);  // 10 levels above its median, 4 allowed
  EXPECT_EQ(fg_[3], 0);
  EXPECT_EQ(foreground_count(), 1);
  step(220);
  EXPECT_EQ(foreground_count(), kW * kH);
}

TEST(MixtureParams, RatesFollowTimeConstantsInFrames) {
  SegmenterConfig c;
  c.frame_rate_hz = 120.0F;
  c.adaptation_time_s = 1.0F;
  c.absorption_time_s = 4.0F;
  EXPECT_EQ(MixtureParams::from(c).rate_q15, 273);  // 32768 / 120
  EXPECT_EQ(MixtureParams::from(c).weight_rate_q15, 68);
  c.frame_rate_hz = 30.0F;
  EXPECT_EQ(MixtureParams::from(c).rate_q15, 1092);
}

TEST(MixtureParams, ConvertsUnitsToFixedPoint) {
  SegmenterConfig c;
  c.match_sigmas = 2.5F;
  c.min_sigma_luma = 2.0F;
  c.shadow_ratio_min = 0.5F;
  const MixtureParams p = MixtureParams::from(c);
  EXPECT_EQ(p.limit_min_q7, 5 * 128);  // 2.5 sigma of 2 luma
  EXPECT_EQ(p.shadow_min_q15, 16384);
  EXPECT_EQ(MixtureParams::from(SegmenterConfig{}).shadow_rim_min_q15, 27853);  // 0.85
}

}  // namespace
}  // namespace stridecam
