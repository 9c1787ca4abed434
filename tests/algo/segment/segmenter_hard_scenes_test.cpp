// Scenes where a part of the runner misleads the segmenter: clothing that
// matches the wall.
#include <gtest/gtest.h>

#include <cstdio>

#include "algo/segment/segmenter.hpp"
#include "tests/algo/segment/scene_run.hpp"

namespace stridecam {
namespace {

using testing::SceneRun;
using testing::test_config;

// The share of the truth's pixels in rows [y0, y1) that the silhouette has.
double recall_in_rows(const SegmentationFrame& f, ConstGrayView truth, int y0, int y1) {
  long hit = 0, all = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < truth.width; ++x) {
      if (truth.at(x, y) == 0) continue;
      ++all;
      hit += f.silhouette.at(x, y) != 0;
    }
  return all == 0 ? 0.0 : static_cast<double>(hit) / static_cast<double>(all);
}

// Shorts the wall's grey (the runner's hips shown as background) cut the
// trunk off the legs by more than a part's reach once the runner has been
// seen whole: both pieces are still the runner, held by the zone he keeps.
TEST(SegmenterHardScenes, LegsCutOffByShortsTheWallsGreyStayWithTheTrunk) {
  SceneRun run;
  ASSERT_TRUE(run.seg.configure(test_config(), 320, 240).is_ok());
  run.learn();
  for (int t = 0; t < 30; ++t)
    ASSERT_TRUE(run.step(t).is_ok());  // seen whole
  run.options.hidden_from_row = 95.0F;
  run.options.hidden_to_row = 150.0F;
  double worst_head = 1.0, worst_legs = 1.0;
  for (int t = 30; t < 150; ++t) {
    auto r = run.step(t);
    ASSERT_TRUE(r.is_ok());
    ASSERT_TRUE(r->runner_found);
    worst_head = std::min(worst_head, recall_in_rows(*r, run.scene.truth(), 0, 95));
    worst_legs = std::min(worst_legs, recall_in_rows(*r, run.scene.truth(), 150, 240));
  }
  std::printf("worst recall: head and trunk %.3f, legs %.3f\n", worst_head, worst_legs);
  EXPECT_GT(worst_head, 0.9);  // measured 0.995 and 0.995; joined by reach alone, 0 and 0
  EXPECT_GT(worst_legs, 0.9);
}

}  // namespace
}  // namespace stridecam
