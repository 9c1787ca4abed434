#include "algo/segment/segmenter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/algo/segment/synthetic_scene.hpp"
#include "tests/support/allocation_guard.hpp"

namespace stridecam {
namespace {

using testing::f1_score;
using testing::SceneOptions;
using testing::SyntheticScene;

constexpr int kLearningFrames = 30;

SegmenterConfig test_config() {
  SegmenterConfig c;
  c.learning_frames = kLearningFrames;
  return c;
}

// Learns on an empty scene, then runs `frames` frames with a running figure.
struct SceneRun {
  explicit SceneRun(int w = 320, int h = 240) : scene(w, h), options{} {
    options.width = w;
    options.height = h;
  }
  void learn() {
    for (int i = 0; i < kLearningFrames; ++i) {
      auto r = seg.process(scene.render(options));
      ASSERT_TRUE(r.is_ok()) << r.status().message();
      ASSERT_EQ(r->phase, i + 1 < kLearningFrames ? SegmentationPhase::kLearning
                                                  : SegmentationPhase::kTracking);
    }
  }
  // Renders frame `t` of a runner who stays put (treadmill) with swinging legs.
  Result<SegmentationFrame> step(int t) {
    options.runner_visible = true;
    options.leg_phase_rad = 0.1F * static_cast<float>(t);
    options.runner_x = 160.0F * static_cast<float>(options.width) / 320.0F +
                       3.0F * std::sin(0.05F * static_cast<float>(t));
    return seg.process(scene.render(options));
  }
  SyntheticScene scene;
  SceneOptions options;
  Segmenter seg;
};

TEST(Segmenter, SegmentsTheRunnerAfterLearning) {
  SceneRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 320, 240).is_ok());
  run.learn();
  double worst = 1.0;
  for (int t = 0; t < 60; ++t) {
    auto r = run.step(t);
    ASSERT_TRUE(r.is_ok());
    ASSERT_TRUE(r->runner_found);
    worst = std::min(worst, f1_score(r->silhouette, run.scene.truth()));
  }
  EXPECT_GT(worst, 0.95);
}

TEST(Segmenter, AStationaryRunnerIsNeverAbsorbed) {
  SceneRun run(160, 120);
  ASSERT_TRUE(run.seg.configure(test_config(), 160, 120).is_ok());
  run.learn();
  double first = 0.0, last = 0.0;
  // 20 s at 120 fps: forty time constants of the background's adaptation.
  for (int t = 0; t < 2400; ++t) {
    auto r = run.step(t);
    ASSERT_TRUE(r.is_ok());
    if (t < 100) first += f1_score(r->silhouette, run.scene.truth()) / 100;
    if (t >= 2300) last += f1_score(r->silhouette, run.scene.truth()) / 100;
  }
  EXPECT_GT(first, 0.93);
  EXPECT_NEAR(last, first, 0.01);
}

// Mains flicker at 240 fps: the light alternates by 16 % from one frame to
// the next, over a bright wall (a 30-level swing).
float flicker_gain(int frame) {
  return frame % 2 ? 1.08F : 0.92F;
}

struct FlickerRun : SceneRun {
  FlickerRun() : SceneRun(160, 120) {
    scene.use_grey_wall(190.0F, 2.0F);
    options.runner_luma = 90;
  }
  // The worst F1 over 100 flickering frames after 20 to settle.
  double worst_f1() {
    double worst = 1.0;
    for (int t = 0; t < 120; ++t) {
      options.gain = flicker_gain(t);
      auto r = step(t);
      if (!r.is_ok()) return 0.0;
      if (t >= 20) worst = std::min(worst, f1_score(r->silhouette, scene.truth()));
    }
    return worst;
  }
};

// The empty treadmill under flicker is still empty (a frame-to-frame ratio is
// not somebody moving), and each frame's light is undone whole.
TEST(Segmenter, LearnsAndTracksUnderFrameToFrameFlicker) {
  FlickerRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 160, 120).is_ok());
  for (int i = 0; i < kLearningFrames; ++i) {
    run.options.gain = flicker_gain(i);
    auto r = run.seg.process(run.scene.render(run.options));
    ASSERT_TRUE(r.is_ok()) << "learning frame " << i << ": " << r.status().message();
  }
  ASSERT_EQ(run.seg.phase(), SegmentationPhase::kTracking);
  EXPECT_GT(run.worst_f1(), 0.9);
}

// Flicker that starts after learning (the lamps warm up, the camera's
// exposure changes): each frame's light must be undone whole; a transform
// that only approached it left every other frame lit up foreground.
TEST(Segmenter, TracksWhenFlickerStartsAfterLearning) {
  FlickerRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 160, 120).is_ok());
  run.learn();
  EXPECT_GT(run.worst_f1(), 0.9);
}

TEST(Segmenter, FollowsSlowLightingWithoutLosingTheRunner) {
  SceneRun run(160, 120);
  ASSERT_TRUE(run.seg.configure(test_config(), 160, 120).is_ok());
  run.learn();
  double last = 0.0;
  for (int t = 0; t < 2400; ++t) {
    run.options.gain = 1.0F + 0.25F * static_cast<float>(t) / 2400.0F;  // +25 % over 20 s
    auto r = run.step(t);
    ASSERT_TRUE(r.is_ok());
    if (t >= 2300) last += f1_score(r->silhouette, run.scene.truth()) / 100;
  }
  EXPECT_GT(last, 0.90);
}

// Light that drops by a fifth in one second while the runner stays, in video
// levels (black at 16): every level above 16 scales, so dark and bright
// pixels change by different ratios. The background under and around the
// runner may not learn; the brightness fit must map them all back.
TEST(Segmenter, FollowsLightInVideoLevelsAroundARunnerWhoStays) {
  SceneRun run(160, 120);
  run.options.black_level = 16.0F;
  ASSERT_TRUE(run.seg.configure(test_config(), 160, 120).is_ok());
  run.learn();
  double last = 0.0;
  for (int t = 0; t < 360; ++t) {
    run.options.gain = 1.0F - 0.2F * static_cast<float>(std::min(t, 120)) / 120.0F;
    auto r = run.step(t);
    ASSERT_TRUE(r.is_ok());
    if (t >= 260) last += f1_score(r->silhouette, run.scene.truth()) / 100;
  }
  std::printf("F1 over the last 100 frames: %.4f\n", last);
  EXPECT_GT(last, 0.85);  // measured 0.91 (0.99 in steady light); with the gain alone 0.11
}

// Mean F1 over frames 10..39 of a runner in front of a grey wall of its own
// luma: only the wall's grain, which the runner hides, gives most of it away.
double grey_on_grey_f1(const SegmenterConfig& config) {
  SceneRun run(160, 120);
  run.scene.use_grey_wall(120.0F, 4.0F);
  run.options.runner_luma = 120;
  run.options.noise_sigma = 1.0F;
  if (!run.seg.configure(config, 160, 120).is_ok()) return 0.0;
  run.learn();
  double sum = 0.0;
  for (int t = 0; t < 40; ++t) {
    auto r = run.step(t);
    if (!r.is_ok()) return 0.0;
    if (t >= 10) sum += f1_score(r->silhouette, run.scene.truth()) / 30;
  }
  return sum;
}

TEST(Segmenter, FindsARunnerWhoseLumaMatchesTheBackground) {
  SegmenterConfig without = test_config();
  without.texture_cue = false;
  const double f1 = grey_on_grey_f1(test_config()), f1_luma_only = grey_on_grey_f1(without);
  // Measured 0.71 (luma only 0.39); 0.84 before the encoder-noise floor
  // (noise_floor.hpp), which takes the faintest differences for noise.
  EXPECT_GT(f1, 0.68) << "luma only: " << f1_luma_only;
  EXPECT_GT(f1, f1_luma_only + 0.3);
}

// Recall over the runner's hips and F1 over frames 40..99, with the hips
// like the background from frame 30 on (the zone is held from the frames before).
struct HipsResult {
  double f1 = 0.0, hips_recall = 0.0;
};
HipsResult hips_like_background_run(const SegmenterConfig& config) {
  SceneRun run(160, 120);
  HipsResult out;
  if (!run.seg.configure(config, 160, 120).is_ok()) return out;
  run.learn();
  long hips = 0, hips_found = 0;
  for (int t = 0; t < 100; ++t) {
    run.options.hips_like_background = t >= 30;
    auto r = run.step(t);
    if (!r.is_ok()) return {};
    if (t < 40) continue;
    const ConstGrayView truth = run.scene.truth();
    out.f1 += f1_score(r->silhouette, truth) / 60;
    const float scale = static_cast<float>(truth.height) / 240.0F;  // the scene's
    for (int y = 0; y < truth.height; ++y) {
      if (!SyntheticScene::in_hips(static_cast<float>(y), scale)) continue;
      for (int x = 0; x < truth.width; ++x) {
        if (truth.at(x, y) == 0) continue;
        ++hips;
        hips_found += r->silhouette.at(x, y) != 0;
      }
    }
  }
  out.hips_recall = hips > 0 ? static_cast<double>(hips_found) / static_cast<double>(hips) : 0.0;
  return out;
}

// Trunk and legs apart by more than a part's reach: the legs still join
// through the held zone, and the hips between them are bridged. Measured:
// F1 0.955 (trunk only 0.573), hips recall 0.775 (trunk only 0).
TEST(Segmenter, BridgesTrunkAndLegsAcrossHipsThatMatchTheBackground) {
  SegmenterConfig without = test_config();
  without.min_held_part_area_fraction = 0.0F;
  const HipsResult with_bridge = hips_like_background_run(test_config());
  const HipsResult trunk_only = hips_like_background_run(without);
  EXPECT_GT(with_bridge.f1, 0.9) << "without: " << trunk_only.f1;
  EXPECT_GT(with_bridge.hips_recall, 0.7) << "without: " << trunk_only.hips_recall;
  EXPECT_LT(trunk_only.f1, 0.8);
}

TEST(Segmenter, ShadowsAreNotPartOfTheSilhouette) {
  SegmenterConfig with = test_config(), without = test_config();
  without.suppress_shadows = false;
  double f1_with = 0.0, f1_without = 0.0;
  for (const bool suppress : {true, false}) {
    SceneRun run;
    ASSERT_TRUE(run.seg.configure(suppress ? with : without, 320, 240).is_ok());
    run.learn();
    run.options.shadow = true;
    // The shadow test runs near the floor line, which the first frames find.
    double sum = 0.0;
    for (int t = 0; t < 40; ++t) {
      auto r = run.step(t);
      ASSERT_TRUE(r.is_ok());
      if (t >= 10) sum += f1_score(r->silhouette, run.scene.truth()) / 30;
    }
    (suppress ? f1_with : f1_without) = sum;
  }
  // Measured 0.917 with suppression, 0.868 without. The texture cue also
  // runs in the shadow band (for a light shoe on the belt, see
  // Segmenter::keep_cue_outside_dark_shadow) and admits a few pixels of the
  // shadow's rim here.
  EXPECT_GT(f1_with, 0.91) << "without suppression: " << f1_without;
  EXPECT_GT(f1_with, f1_without + 0.04);
}

TEST(Segmenter, ReportsARunnerPresentFromTheFirstFrameAndAcceptsABackgroundImage) {
  SceneRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 320, 240).is_ok());
  Status last = Status::ok();
  for (int t = 0; t < kLearningFrames && last.is_ok(); ++t)
    last = run.step(t * 3).status();
  ASSERT_FALSE(last.is_ok());
  EXPECT_EQ(last.code(), StatusCode::kFailedPrecondition);
  // It says what went wrong; which flag fixes it is the app's to say.
  EXPECT_NE(last.message().find("no empty background"), std::string_view::npos) << last.message();
  EXPECT_EQ(last.message().find("--"), std::string_view::npos) << last.message();
  EXPECT_EQ(run.seg.phase(), SegmentationPhase::kNoEmptyBackground);
  EXPECT_FALSE(run.step(99).is_ok());  // stays refused until told what the background is

  SceneOptions empty = run.options;
  empty.runner_visible = false;
  ASSERT_TRUE(run.seg.set_background(run.scene.render(empty)).is_ok());
  auto r = run.step(100);
  ASSERT_TRUE(r.is_ok());
  EXPECT_GT(f1_score(r->silhouette, run.scene.truth()), 0.9);
}

// A runner passing by, in view in every frame of the clip: the frames give
// the background (each pixel's median) and then the silhouettes. 150 frames
// overflow the 64 kept samples twice (every 4th frame ends up kept).
TEST(Segmenter, LearnsTheBackgroundFromAClipARunnerPassesThrough) {
  SceneRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 320, 240).is_ok());
  EXPECT_EQ(run.seg.set_background_from_samples().code(), StatusCode::kFailedPrecondition);
  constexpr int kFrames = 150;
  auto pass = [&](int t) {
    run.options.runner_visible = true;
    run.options.leg_phase_rad = 0.3F * static_cast<float>(t);
    run.options.runner_x = 30.0F + 260.0F * static_cast<float>(t) / kFrames;
    return run.scene.render(run.options);
  };
  for (int t = 0; t < kFrames; ++t)
    ASSERT_TRUE(run.seg.add_background_sample(pass(t)).is_ok());
  ASSERT_TRUE(run.seg.set_background_from_samples().is_ok());
  EXPECT_EQ(run.seg.phase(), SegmentationPhase::kTracking);
  double worst = 1.0;
  for (int t = 0; t < kFrames; t += 5) {
    auto r = run.seg.process(pass(t));
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    ASSERT_TRUE(r->runner_found) << "frame " << t;
    worst = std::min(worst, f1_score(r->silhouette, run.scene.truth()));
  }
  EXPECT_GT(worst, 0.9);
}

TEST(Segmenter, OutputsAgreeWithEachOther) {
  SceneRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 320, 240).is_ok());
  run.learn();
  // Several frames: the bytes the runner left in earlier frames are cleared.
  for (int t = 5; t < 40; t += 7) {
    auto r = run.step(t);
    ASSERT_TRUE(r.is_ok() && r->runner_found);
    int area = 0;
    PixelBox drawn;
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 320; ++x) {
        const bool on = r->silhouette.at(x, y) != 0;
        ASSERT_EQ(on, r->silhouette_bits.get(x, y)) << x << "," << y << " frame " << t;
        if (on) drawn = drawn.united({x, y, x + 1, y + 1});
        area += on;
      }
    EXPECT_EQ(area, r->runner_area_px);
    EXPECT_EQ(drawn.x0, r->runner_box.x0);
    EXPECT_EQ(drawn.y0, r->runner_box.y0);
    EXPECT_EQ(drawn.x1, r->runner_box.x1);
    EXPECT_EQ(drawn.y1, r->runner_box.y1);
  }
}

TEST(Segmenter, DownsamplesTwiceTheProcessingSize) {
  SceneRun run(640, 360);
  SegmenterConfig c = test_config();
  ASSERT_TRUE(run.seg.configure(c, 640, 360).is_ok());
  EXPECT_EQ(run.seg.processing_width(), 320);
  EXPECT_EQ(run.seg.processing_height(), 180);
  run.learn();
  auto r = run.step(3);
  ASSERT_TRUE(r.is_ok() && r->runner_found);
  EXPECT_EQ(r->silhouette.width, 320);
  EXPECT_EQ(r->silhouette.height, 180);
}

TEST(Segmenter, RegionOfInterestKeepsOutAnotherMover) {
  SceneRun run;
  SegmenterConfig c = test_config();
  c.roi = {0.0F, 0.0F, 0.7F, 1.0F};
  ASSERT_TRUE(run.seg.configure(c, 320, 240).is_ok());
  run.learn();
  auto r = run.step(0);
  ASSERT_TRUE(r.is_ok() && r->runner_found);
  EXPECT_LE(r->search_box.x1, 224);
  EXPECT_LE(r->runner_box.x1, 224);
}

TEST(Segmenter, RejectsBadFramesWithoutTouchingThem) {
  Segmenter seg;
  std::vector<std::uint8_t> pixels(320 * 240, 0);
  EXPECT_EQ(seg.process({pixels.data(), 320, 240, 320}).status().code(),
            StatusCode::kFailedPrecondition);  // not configured
  EXPECT_FALSE(seg.configure(test_config(), 0, 240).is_ok());
  EXPECT_FALSE(seg.configure(test_config(), 4, 4).is_ok());
  ASSERT_TRUE(seg.configure(test_config(), 320, 240).is_ok());
  EXPECT_EQ(seg.process(ConstGrayView{}).status().code(), StatusCode::kInvalidArgument);
  const ConstGrayView luma{pixels.data(), 320, 240, 320}, chroma{pixels.data(), 160, 120, 160};
  EXPECT_EQ(seg.process({luma, chroma, {}}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(seg.process({luma, chroma, {pixels.data(), 160, 119, 160}}).status().code(),
            StatusCode::kInvalidArgument);  // not 4:2:0 of the luma
  EXPECT_EQ(seg.process({luma, chroma, {pixels.data(), 160, 120, 80}}).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(seg.process({pixels.data(), 160, 120, 160}).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(seg.process({pixels.data(), 320, 240, 100}).status().code(),
            StatusCode::kInvalidArgument);  // stride shorter than a row
  EXPECT_EQ(seg.process({nullptr, 320, 240, 320}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(seg.set_background({pixels.data(), 10, 10, 10}).code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(seg.process({pixels.data(), 320, 240, 320}).is_ok());  // still usable
  EXPECT_TRUE(seg.process({luma, chroma, chroma}).is_ok());          // with colour too
}

TEST(Segmenter, SteadyStateAllocatesNothing) {
  SceneRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 320, 240).is_ok());
  run.learn();
  std::vector<std::vector<std::uint8_t>> frames;
  for (int t = 0; t < 20; ++t) {
    const ConstGrayView f = run.scene.render([&] {
      SceneOptions o = run.options;
      o.runner_visible = true;
      o.leg_phase_rad = 0.3F * static_cast<float>(t);
      return o;
    }());
    frames.emplace_back(f.data, f.data + 320 * 240);
  }
  testing::AllocationGuard guard;
  for (int i = 0; i < 200; ++i) {
    auto r = run.seg.process({frames[static_cast<std::size_t>(i % 20)].data(), 320, 240, 320});
    ASSERT_TRUE(r.is_ok());
  }
  EXPECT_EQ(guard.allocations(), 0U);
}

}  // namespace
}  // namespace stridecam
