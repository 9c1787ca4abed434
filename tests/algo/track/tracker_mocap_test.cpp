// The tracker against real motion capture: the generator renders the RBDS001
// treadmill trial (Fukuchi et al. 2017) as a side view, the tracker sees its
// exact silhouettes (segmentation is scored on its own), and the tracked
// segment angles are compared with the markers' angles frame by frame. A body
// model whose shape does not fit a shod runner (the foot tilting to reach the
// sole, ~10 degrees of bias), a search that loses a leg, or legs labelled
// wrongly over the clip (label_near_chains) fail here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "algo/track/contract_angles.hpp"
#include "algo/track/leg_labelling.hpp"
#include "algo/track/tracker.hpp"
#include "tests/support/pearson.hpp"
#include "tests/synth/clip_renderer.hpp"
#include "tests/synth/generator.hpp"
#include "tests/synth/test_support.hpp"

namespace stridecam {
namespace {

struct Pairs {
  std::vector<double> tracked, truth;
};

double bias(const Pairs& p) {
  double sum = 0;
  for (std::size_t i = 0; i < p.tracked.size(); ++i)
    sum += p.tracked[i] - p.truth[i];
  return sum / static_cast<double>(p.tracked.size());
}

TEST(TrackerOnMotionCapture, LegSegmentsFollowTheMarkers) {
  synth::testing::require_data();
  Result<synth::ClipOptions> options = synth::scenario_by_name("nominal");
  ASSERT_TRUE(options.is_ok());
  options->seconds = 5.0;  // 2 s empty, then about four strides
  synth::Motion motion;
  ASSERT_TRUE(synth::load_prepared_motion(*options, &motion).is_ok());
  synth::MotionLoop loop;
  ASSERT_TRUE(loop.configure(&motion).is_ok());
  synth::ClipRenderer renderer;
  ASSERT_TRUE(renderer.configure(*options, &motion, &loop).is_ok());

  const int w = options->width / 2, h = options->height / 2;
  TrackerConfig config;
  config.width_px = w;
  config.height_px = h;
  config.fps = static_cast<float>(options->fps);
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config).is_ok());

  // Segment angles of the contract, anatomical sides: trunk .. l_foot.
  constexpr int kFirstLegColumn = synth::kRThigh, kLegColumns = 6;
  Pairs pairs[kLegColumns];
  cv::Mat gray, small_gray, small_mask;
  int tracked = 0, running = 0;
  // Every frame's estimate and truth, for the legs labelled over the whole
  // clip afterwards (as `stridecam analyze` labels them): the frames before
  // the live labels were decided count too.
  std::vector<PoseEstimate> estimates;
  std::vector<synth::FrameTruth> truths;
  for (int i = renderer.empty_frames(); i < renderer.frame_count(); ++i) {
    synth::FrameTruth truth;
    renderer.render(i, &truth);
    cv::cvtColor(renderer.frame(), gray, cv::COLOR_BGR2GRAY);
    cv::resize(gray, small_gray, {w, h}, 0, 0, cv::INTER_AREA);
    cv::resize(renderer.mask(), small_mask, {w, h}, 0, 0, cv::INTER_AREA);
    cv::threshold(small_mask, small_mask, 127, 255, cv::THRESH_BINARY);
    const SilhouetteFrame frame{{small_mask.data, w, h, static_cast<int>(small_mask.step)},
                                {small_gray.data, w, h, static_cast<int>(small_gray.step)}};
    Result<PoseEstimate> pose = tracker.track(frame);
    ASSERT_TRUE(pose.is_ok());
    estimates.push_back(*pose);
    truths.push_back(truth);
  }
  // The optimiser exchanging the chains where the legs cross, and the live
  // labels not following: from where the thighs part after the first
  // crossing after mid-clip, every estimate as if its chains were on each
  // other's legs. The labelling must find that from the clip's own evidence.
  std::size_t exchanged_from = estimates.size() / 2;
  const auto thigh_gap = [&](std::size_t k) {
    const BodyPose& p = estimates[k].pose;
    return p.rotation_rad[index_of(kLegChain[0][0])] - p.rotation_rad[index_of(kLegChain[1][0])];
  };
  while (exchanged_from + 1 < estimates.size() &&
         !(estimates[exchanged_from].valid && estimates[exchanged_from + 1].valid &&
           thigh_gap(exchanged_from) * thigh_gap(exchanged_from + 1) <= 0.0F))
    ++exchanged_from;
  while (exchanged_from < estimates.size() &&
         std::fabs(thigh_gap(exchanged_from)) < LegLabellingConfig{}.crossing_gap_rad)
    ++exchanged_from;
  for (std::size_t k = exchanged_from; k < estimates.size(); ++k) {
    PoseEstimate& e = estimates[k];
    e.pose = with_legs_swapped(e.pose);
    e.side_vote = -e.side_vote;
    if (e.valid) e.angles = with_sides_swapped(e.angles);
  }
  std::vector<LegLabelFrame> leg_frames;
  for (const PoseEstimate& e : estimates)
    leg_frames.push_back(leg_label_frame_of(e));
  std::vector<std::uint8_t> swap(estimates.size());
  ASSERT_TRUE(sides_to_swap(leg_frames, {}, swap).is_ok());
  int relabelled = 0;
  for (std::size_t k = 0; k < estimates.size(); ++k) {
    PoseEstimate& pose = estimates[k];
    const synth::FrameTruth& truth = truths[k];
    // The model is generated at the end of its window (generation_window_s).
    if (static_cast<int>(k) + 1 < static_cast<int>(config.generation_window_s * config.fps))
      continue;
    ++running;
    if (!pose.valid || !truth.valid) continue;
    ++tracked;
    if (swap[k] != 0) {
      pose.angles = with_sides_swapped(pose.angles);
      ++relabelled;
    }
    const float* angles[kLegColumns] = {
        &pose.angles.thigh_deg[kRight], &pose.angles.thigh_deg[kLeft],
        &pose.angles.shank_deg[kRight], &pose.angles.shank_deg[kLeft],
        &pose.angles.foot_deg[kRight],  &pose.angles.foot_deg[kLeft]};
    for (int c = 0; c < kLegColumns; ++c) {
      pairs[c].tracked.push_back(*angles[c]);
      pairs[c].truth.push_back(truth.angles[static_cast<std::size_t>(kFirstLegColumn + c)]);
    }
  }
  std::printf("%d of %d tracked frames relabelled; chains exchanged from frame %zu of %zu\n",
              relabelled, tracked, exchanged_from, estimates.size());
  EXPECT_LT(exchanged_from, estimates.size() * 3 / 4);
  EXPECT_GE(tracked, running * 99 / 100) << "valid frames once the runner is in view";
  const char* names[kLegColumns] = {"r_thigh", "l_thigh", "r_shank", "l_shank", "r_foot", "l_foot"};
  for (int c = 0; c < kLegColumns; ++c) {
    const double r = stridecam::testing::pearson_r(pairs[c].tracked, pairs[c].truth);
    const double b = bias(pairs[c]);
    std::printf("%-8s r %.4f bias %+.2f deg (%zu frames)\n", names[c], r, b,
                pairs[c].tracked.size());
    EXPECT_GE(r, 0.98) << names[c];
    EXPECT_LE(std::abs(b), 4.0) << names[c] << " bias, degrees";
  }
}

}  // namespace
}  // namespace stridecam
