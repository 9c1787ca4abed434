// A segmenter run on the synthetic scene: learning on the empty scene, then
// frames of a runner who stays put (a treadmill) with swinging legs.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "algo/segment/segmenter.hpp"
#include "tests/algo/segment/synthetic_scene.hpp"

namespace stridecam::testing {

inline constexpr int kLearningFrames = 30;

inline SegmenterConfig test_config() {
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

}  // namespace stridecam::testing
