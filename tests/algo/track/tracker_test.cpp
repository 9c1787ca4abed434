// The optimiser against its own model: silhouettes rendered from the model at
// known poses along a running-like cycle must be registered back to those
// poses. (Accuracy against real motion capture is the tracking benchmark's.)
#include "algo/track/tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "algo/body/model_text_format.hpp"
#include "algo/body/proportional_model.hpp"
#include "algo/track/contract_angles.hpp"
#include "tests/algo/track/track_test_scene.hpp"
#include "tests/support/allocation_guard.hpp"

namespace stridecam {
namespace {

using namespace track_test;  // NOLINT(google-build-using-namespace)

BodyModel truth_model(Facing facing) {
  return test_model(facing);
}

// A running-like cycle (image rotations; facing right, + turns the distal end
// backwards). Its phase runs backwards so that the straight leg sweeps back
// as a stance leg does: the lower ankle moves behind the runner, as the belt
// carries it (BeltDirection reads that).
BodyPose cycle_pose(float phase, Facing facing) {
  const float w = -2 * 3.14159265F * phase;
  const float sign = facing == Facing::kRight ? 1.0F : -1.0F;
  BodyPose p;
  p.tx_px = 1.5F * std::sin(w);
  p.ty_px = -2.0F + 1.5F * std::cos(2 * w);
  p.rotation_rad[index_of(BodySegment::kTrunk)] = sign * 8 * kRad;
  p.rotation_rad[index_of(BodySegment::kPelvis)] = sign * (5 + 2 * std::sin(2 * w)) * kRad;
  for (int side = 0; side < 2; ++side) {
    const float ws = w + static_cast<float>(side) * 3.14159265F;
    const float thigh = 10 + 30 * std::sin(ws);
    const float knee = 45 - 40 * std::cos(ws - 0.5F);
    const float foot = 5 + 20 * std::sin(ws + 0.8F);
    p.rotation_rad[index_of(kLegChain[side][0])] = -sign * thigh * kRad;
    p.rotation_rad[index_of(kLegChain[side][1])] = -sign * (thigh - knee) * kRad;
    p.rotation_rad[index_of(kLegChain[side][2])] = -sign * (thigh - knee + foot) * kRad;
  }
  return p;
}

class Renderer {
 public:
  explicit Renderer(const BodyModel& model) : bytes_(kWidth * kHeight, 0) {
    EXPECT_TRUE(cost_.configure(kWidth, kHeight).is_ok());
    cost_.set_model(model);
    words_.assign(BitMaskView::words_for(kWidth, kHeight), 0);
    bits_ = BitMaskView::over(words_, kWidth, kHeight);
  }
  ConstGrayView render(const BodyPose& pose) {
    RowRange rows;
    cost_.draw_segments(pose, kAll, bits_, &rows);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x)
        bytes_[y * kWidth + x] = bits_.get(x, y) ? 255 : 0;
    }
    return {bytes_.data(), kWidth, kHeight, kWidth};
  }
  ConstGrayView empty() {
    std::fill(bytes_.begin(), bytes_.end(), 0);
    return {bytes_.data(), kWidth, kHeight, kWidth};
  }
  SegmentAngles angles(const BodyPose& pose, Facing facing) {
    const SegmentTransforms t = segment_transforms(cost_.model(), cost_.trunk_pivot(), pose);
    return contract_segment_angles(posed_landmarks(cost_.model(), t), facing, true);
  }

 private:
  PoseCost cost_;
  std::vector<std::uint64_t> words_;
  BitMaskView bits_;
  std::vector<std::uint8_t> bytes_;
};

TrackerConfig config_for(FacingChoice facing) {
  TrackerConfig c;
  c.width_px = kWidth;
  c.height_px = kHeight;
  c.fps = 120;
  c.facing = facing;
  // These tests count from the first frame: the model is made on it.
  // AModelIsMadeFromASilhouetteTypicalOfItsWindow tests the window.
  c.generation_window_s = 0;
  return c;
}

struct Errors {
  float thigh_shank_rms_deg = 0;  // over both legs, best labelling per frame
  float foot_rms_deg = 0;
  float trunk_rms_deg = 0;
  int valid = 0;
};

// Tracks `frames` frames of the cycle (1.4 strides per second at 120 fps).
Errors track_cycle(Tracker& tracker, Renderer& renderer, Facing facing, int frames) {
  Errors e;
  double limb_sq = 0;
  double foot_sq = 0;
  double trunk_sq = 0;
  int n = 0;
  for (int f = 0; f < frames; ++f) {
    const BodyPose truth = cycle_pose(static_cast<float>(f) * 1.4F / 120.0F, facing);
    Result<PoseEstimate> r = tracker.track({renderer.render(truth), {}});
    EXPECT_TRUE(r.is_ok());
    if (!r->valid) continue;
    ++e.valid;
    const SegmentAngles t = renderer.angles(truth, facing);
    // Without luma the sides are not told apart: compare with the better labelling.
    double best_limb = 1e30;
    double best_foot = 0;
    for (int swap = 0; swap < 2; ++swap) {
      double limb = 0;
      double foot = 0;
      for (int side = 0; side < 2; ++side) {
        const int other = swap ? 1 - side : side;
        const double dt = r->angles.thigh_deg[side] - t.thigh_deg[other];
        const double ds = r->angles.shank_deg[side] - t.shank_deg[other];
        const double df = r->angles.foot_deg[side] - t.foot_deg[other];
        limb += dt * dt + ds * ds;
        foot += df * df;
      }
      if (limb < best_limb) {
        best_limb = limb;
        best_foot = foot;
      }
    }
    const double dtrunk = r->angles.trunk_deg - t.trunk_deg;
    limb_sq += best_limb / 4;
    foot_sq += best_foot / 2;
    trunk_sq += dtrunk * dtrunk;
    ++n;
  }
  if (n > 0) {
    e.thigh_shank_rms_deg = static_cast<float>(std::sqrt(limb_sq / n));
    e.foot_rms_deg = static_cast<float>(std::sqrt(foot_sq / n));
    e.trunk_rms_deg = static_cast<float>(std::sqrt(trunk_sq / n));
  }
  return e;
}

// Bounds are about 1.5x what the tracker reaches here (thighs and shanks
// 1.3-2.8 deg RMS, feet 5-7.6, trunk ~1): a regression fails them.
TEST(Tracker, RecoversRenderedPosesOfItsOwnModelFamily) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config_for(FacingChoice::kRight)).is_ok());
  const Errors e = track_cycle(tracker, renderer, Facing::kRight, 240);
  EXPECT_EQ(e.valid, 240);
  EXPECT_LT(e.thigh_shank_rms_deg, 4.0F);
  EXPECT_LT(e.foot_rms_deg, 11.0F);
  EXPECT_LT(e.trunk_rms_deg, 2.5F);
  EXPECT_EQ(tracker.facing(), Facing::kRight);
}

TEST(Tracker, DetectsFacingLeftAndTracksIt) {
  Renderer renderer(truth_model(Facing::kLeft));
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config_for(FacingChoice::kAuto)).is_ok());
  const Errors e = track_cycle(tracker, renderer, Facing::kLeft, 120);
  EXPECT_EQ(tracker.facing(), Facing::kLeft);
  EXPECT_EQ(e.valid, 120);
  EXPECT_LT(e.thigh_shank_rms_deg, 4.0F);
  EXPECT_LT(e.foot_rms_deg, 11.0F);
}

// A given facing is used as given, with the mirrored model's fit as
// evidence: a wrong one is contradicted, a right one is not, and automatic
// facing screens no extra model.
TEST(Tracker, AGivenFacingIsCheckedAgainstItsMirror) {
  Renderer renderer(truth_model(Facing::kRight));
  const ConstGrayView first = renderer.render(cycle_pose(0, Facing::kRight));
  for (FacingChoice given : {FacingChoice::kLeft, FacingChoice::kRight, FacingChoice::kAuto}) {
    Tracker tracker;
    ASSERT_TRUE(tracker.configure(config_for(given)).is_ok());
    ASSERT_TRUE(tracker.track({first, {}}).is_ok());
    const FacingEvidence& e = tracker.facing_evidence();
    if (given == FacingChoice::kAuto) {
      EXPECT_FALSE(e.screened);
      continue;
    }
    ASSERT_TRUE(e.screened);
    const bool wrong = given == FacingChoice::kLeft;
    EXPECT_EQ(tracker.facing(), wrong ? Facing::kLeft : Facing::kRight) << "used as given";
    EXPECT_EQ(e.contradicts_given(0.3F), wrong)
        << "given " << e.given_cost << ", mirrored " << e.mirrored_cost;
  }
}

TEST(Tracker, EmptyFramesAreInvalidAndTrackingRecovers) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config_for(FacingChoice::kRight)).is_ok());
  Result<PoseEstimate> r = tracker.track({renderer.empty(), {}});
  ASSERT_TRUE(r.is_ok());
  EXPECT_FALSE(r->valid);
  EXPECT_FALSE(tracker.has_model());
  track_cycle(tracker, renderer, Facing::kRight, 30);
  for (int f = 0; f < 10; ++f)
    EXPECT_FALSE(tracker.track({renderer.empty(), {}})->valid);
  // Back in view: re-acquired within the re-acquisition interval.
  const Errors e = track_cycle(tracker, renderer, Facing::kRight, 60);
  EXPECT_GE(e.valid, 60 - tracker.config().reacquire_interval_frames);
  EXPECT_LT(e.thigh_shank_rms_deg, 5.0F);
}

TEST(Tracker, SteadyStateTrackingDoesNotAllocate) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config_for(FacingChoice::kRight)).is_ok());
  std::vector<std::vector<std::uint8_t>> frames;
  for (int f = 0; f < 120; ++f) {
    const ConstGrayView v =
        renderer.render(cycle_pose(static_cast<float>(f) * 1.4F / 120, Facing::kRight));
    frames.emplace_back(v.data, v.data + kWidth * kHeight);
  }
  ASSERT_TRUE(tracker.track({{frames[0].data(), kWidth, kHeight, kWidth}, {}})->valid);
  testing::AllocationGuard guard;
  int valid = 0;
  for (int f = 1; f < 120; ++f) {
    Result<PoseEstimate> r = tracker.track({{frames[f].data(), kWidth, kHeight, kWidth}, {}});
    valid += r.is_ok() && r->valid ? 1 : 0;
  }
  EXPECT_EQ(guard.allocations(), 0U);
  EXPECT_EQ(valid, 119);
  EXPECT_TRUE(tracker.calibrated());  // the scale calibration ran inside the guard too
}

TEST(Tracker, SameSeedSameAngles) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker a;
  Tracker b;
  ASSERT_TRUE(a.configure(config_for(FacingChoice::kRight)).is_ok());
  ASSERT_TRUE(b.configure(config_for(FacingChoice::kRight)).is_ok());
  for (int f = 0; f < 20; ++f) {
    const ConstGrayView v =
        renderer.render(cycle_pose(static_cast<float>(f) * 1.4F / 120, Facing::kRight));
    const PoseEstimate ra = a.track({v, {}}).value();
    const PoseEstimate rb = b.track({v, {}}).value();
    ASSERT_EQ(ra.valid, rb.valid);
    EXPECT_EQ(ra.angles.thigh_deg[0], rb.angles.thigh_deg[0]);
    EXPECT_EQ(ra.angles.foot_deg[1], rb.angles.foot_deg[1]);
  }
}

// The fewest cost evaluations of a tracked frame over frames 5..39 (no
// acquisition, lost-leg search or scale calibration in it): the budget.
int steady_evaluations(float fps, bool per_frame_period) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  TrackerConfig config = config_for(FacingChoice::kRight);
  config.fps = fps;
  config.budget_per_frame_period = per_frame_period;
  // The stages' budget alone: the range search runs on some frames only (at
  // 30 fps on every one), on top of it.
  config.range_search_interval_frames = 0;
  EXPECT_TRUE(tracker.configure(config).is_ok());
  int fewest = 1 << 30;
  for (int f = 0; f < 40; ++f) {
    const ConstGrayView v =
        renderer.render(cycle_pose(static_cast<float>(f) * 1.4F / 120, Facing::kRight));
    const PoseEstimate r = tracker.track({v, {}}).value();
    if (f >= 5 && r.valid) fewest = std::min(fewest, r.cost_evaluations);
  }
  return fewest;
}

// 8 x 5 trunk + 2 x 9 x 7 legs + 2 x 6 x 5 feet at 120 fps; at 60 fps each
// stage's particles and iterations + 1 grow by sqrt(2): 11 x 7 + 2 x 13 x 10
// + 2 x 8 x 7.
TEST(Tracker, ASlowerCameraGetsTheBudgetOfItsFramePeriod) {
  const TrackerConfig c;
  const int at_120 = c.trunk_particles * (c.trunk_iterations + 1) +
                     2 * c.particles * (c.iterations + 1) +
                     2 * c.foot_particles * (c.foot_iterations + 1);
  EXPECT_EQ(steady_evaluations(120, true), at_120);
  EXPECT_EQ(steady_evaluations(240, true), at_120);  // never less than 120 fps's
  EXPECT_EQ(steady_evaluations(60, false), at_120);
  EXPECT_EQ(steady_evaluations(60, true), 11 * 7 + 2 * 13 * 10 + 2 * 8 * 7);
  EXPECT_EQ(steady_evaluations(30, true), steady_evaluations(60, true));  // at most 2x
}

// The paper's manual route: a label image (segment number per pixel) and a
// landmarks file, here made from the proportional model in a running frame
// with the legs apart (later segments drawn over earlier ones, near leg last).
TEST(Tracker, TracksWithAHandLabelledModel) {
  const BodyModel reference = truth_model(Facing::kRight);
  const BodyPose labelled_frame = cycle_pose(0.75F, Facing::kRight);  // the legs apart
  PoseCost painter;
  ASSERT_TRUE(painter.configure(kWidth, kHeight).is_ok());
  painter.set_model(reference);
  std::vector<std::uint64_t> words(BitMaskView::words_for(kWidth, kHeight));
  const BitMaskView bits = BitMaskView::over(words, kWidth, kHeight);
  std::vector<std::uint8_t> labels(kWidth * kHeight, 0);
  static constexpr BodySegment kPaintOrder[] = {BodySegment::kTrunk,      BodySegment::kPelvis,
                                                BodySegment::kLeftThigh,  BodySegment::kLeftShank,
                                                BodySegment::kLeftFoot,   BodySegment::kRightThigh,
                                                BodySegment::kRightShank, BodySegment::kRightFoot};
  for (const BodySegment s : kPaintOrder) {
    const BodySegment one[] = {s};
    RowRange rows;
    painter.draw_segments(labelled_frame, one, bits, &rows);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        if (bits.get(x, y)) labels[y * kWidth + x] = static_cast<std::uint8_t>(index_of(s) + 1);
      }
    }
  }
  const auto posed = posed_landmarks(
      reference, segment_transforms(reference, trunk_centroid(reference), labelled_frame));
  std::string landmarks = "stridecam-body-model 1\nsize 320 180\nfacing right\n";
  char line[96];
  for (int i = 0; i < kLandmarkCount; ++i) {
    std::snprintf(line, sizeof line, "landmark %s %.3f %.3f\n",
                  landmark_name(static_cast<Landmark>(i)), static_cast<double>(posed[i].x),
                  static_cast<double>(posed[i].y));
    landmarks += line;
  }
  Result<BodyModel> labelled =
      body_model_from_labels({labels.data(), kWidth, kHeight, kWidth}, landmarks);
  ASSERT_TRUE(labelled.is_ok()) << labelled.status().message();

  Renderer renderer(reference);
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config_for(FacingChoice::kRight)).is_ok());
  ASSERT_TRUE(tracker.set_model(labelled.value()).is_ok());
  EXPECT_TRUE(tracker.has_model());
  const Errors e = track_cycle(tracker, renderer, Facing::kRight, 120);
  EXPECT_GE(e.valid, 119);
  EXPECT_LT(e.thigh_shank_rms_deg, 5.0F);
}

TEST(PoseCost, PackedAndBytesSilhouettesGiveTheSameCost) {
  Renderer renderer(truth_model(Facing::kRight));
  const BodyPose pose = cycle_pose(0.3F, Facing::kRight);
  const ConstGrayView bytes = renderer.render(pose);
  std::vector<std::uint64_t> words(BitMaskView::words_for(kWidth, kHeight));
  const BitMaskView bits = BitMaskView::over(words, kWidth, kHeight);
  pack_mask(bytes, bits);
  PoseCost a;
  PoseCost b;
  ASSERT_TRUE(a.configure(kWidth, kHeight).is_ok());
  ASSERT_TRUE(b.configure(kWidth, kHeight).is_ok());
  a.set_model(truth_model(Facing::kRight));
  b.set_model(truth_model(Facing::kRight));
  a.set_silhouette(bytes);
  b.set_silhouette_bits(bits);
  EXPECT_EQ(a.silhouette_stats().area_px, b.silhouette_stats().area_px);
  EXPECT_GT(a.silhouette_stats().area_px, 1000U);
  EXPECT_EQ(a.silhouette_stats().x_first, b.silhouette_stats().x_first);
  EXPECT_FLOAT_EQ(a.silhouette_stats().centroid_x, b.silhouette_stats().centroid_x);
  BodyPose off = pose;
  off.rotation_rad[index_of(BodySegment::kLeftThigh)] += 0.2F;
  EXPECT_EQ(a.full_mismatch(pose), 0U);  // the model drawn at its own pose
  EXPECT_EQ(a.full_mismatch(off), b.full_mismatch(off));
  EXPECT_GT(a.full_mismatch(off), 50U);
}

// Generation picks the scale from one frame and coarse steps; with a
// stature known 6 % short it can only reach 3 % short (its steps are +-3 %).
// The calibration over the first stride brings it back within 2 %.
TEST(Tracker, CalibratesAMisjudgedStature) {
  Renderer renderer(truth_model(Facing::kRight));
  TrackerConfig config = config_for(FacingChoice::kRight);
  config.subject_height_m = 1.0F;
  config.pixels_per_metre = 118.0F * 0.94F;
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config).is_ok());
  track_cycle(tracker, renderer, Facing::kRight, 1);
  const float generated = tracker.generated_stature_px();
  EXPECT_GT(std::abs(generated - 118.0F), 0.025F * 118.0F);
  EXPECT_FALSE(tracker.calibrated());
  const Errors e = track_cycle(tracker, renderer, Facing::kRight, 100);
  ASSERT_TRUE(tracker.calibrated());
  EXPECT_LT(std::abs(tracker.generated_stature_px() - 118.0F), 0.02F * 118.0F) << generated;
  EXPECT_EQ(e.valid, 100);

  config.calibration_frames = 0;  // off: the generated scale stays
  ASSERT_TRUE(tracker.configure(config).is_ok());
  track_cycle(tracker, renderer, Facing::kRight, 100);
  EXPECT_FALSE(tracker.calibrated());
  EXPECT_EQ(tracker.generated_stature_px(), generated);
}

TEST(PoseCost, FloorCostsEveryModelPixelBelowIt) {
  Renderer renderer(truth_model(Facing::kRight));
  const BodyPose pose = cycle_pose(0.3F, Facing::kRight);
  PoseCost cost;
  ASSERT_TRUE(cost.configure(kWidth, kHeight).is_ok());
  cost.set_model(truth_model(Facing::kRight));
  cost.set_silhouette(renderer.render(pose));
  const int bottom = cost.silhouette_stats().rows.last - 1;
  cost.set_floor(bottom, 2);
  EXPECT_EQ(cost.full_mismatch(pose), 0U);  // nothing below the silhouette's lowest row
  // A floor three rows higher: the model's pixels in those rows cost 1 + 2 each.
  cost.set_floor(bottom - 3, 2);
  const std::uint32_t with_floor = cost.full_mismatch(pose);
  cost.set_floor(-1, 0);
  EXPECT_EQ(cost.full_mismatch(pose), 0U);
  EXPECT_GT(with_floor, 0U);
  EXPECT_EQ(with_floor % 2, 0U);
  // The leg stage gives the same whole-image cost, floor included.
  cost.set_floor(bottom - 3, 2);
  BodyPose moved = pose;
  moved.rotation_rad[index_of(BodySegment::kRightFoot)] += 0.3F;
  cost.begin_leg_stage(pose, 0);
  EXPECT_EQ(cost.leg_mismatch(pose), with_floor);
  EXPECT_EQ(cost.leg_mismatch(moved), cost.full_mismatch(moved));
  EXPECT_GT(cost.full_mismatch(moved), with_floor);
}

TEST(Tracker, RejectsWrongSizes) {
  Tracker tracker;
  std::vector<std::uint8_t> small(100, 0);
  EXPECT_EQ(tracker.track({{small.data(), 10, 10, 10}, {}}).status().code(),
            StatusCode::kFailedPrecondition);
  ASSERT_TRUE(tracker.configure(config_for(FacingChoice::kRight)).is_ok());
  EXPECT_EQ(tracker.track({{small.data(), 10, 10, 10}, {}}).status().code(),
            StatusCode::kInvalidArgument);
}

// A copy of `view` with the rows from `first_cleared` down cleared.
std::vector<std::uint8_t> cut_below(ConstGrayView view, int first_cleared) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(view.width) * view.height, 0);
  for (int y = 0; y < std::min(first_cleared, view.height); ++y)
    std::copy(view.row(y), view.row(y) + view.width, out.begin() + std::ptrdiff_t{y} * view.width);
  return out;
}

// A speck (an encoder's blotch in the empty lead-in) is not taken for the
// runner: no model is made from it, and the runner is tracked when she comes.
TEST(Tracker, ASpeckInTheLeadInIsNotTakenForTheRunner) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  ASSERT_TRUE(tracker.configure(config_for(FacingChoice::kRight)).is_ok());
  std::vector<std::uint8_t> speck(static_cast<std::size_t>(kWidth) * kHeight, 0);
  for (int y = 100; y < 112; ++y)
    for (int x = 60; x < 76; ++x)
      speck[static_cast<std::size_t>(y * kWidth + x)] = 255;
  for (int f = 0; f < 20; ++f) {
    Result<PoseEstimate> r = tracker.track({{speck.data(), kWidth, kHeight, kWidth}, {}});
    ASSERT_TRUE(r.is_ok());
    EXPECT_FALSE(r->valid);
  }
  EXPECT_FALSE(tracker.has_model());
  const Errors e = track_cycle(tracker, renderer, Facing::kRight, 60);
  EXPECT_GE(e.valid, 55);
  EXPECT_LT(e.thigh_shank_rms_deg, 5.0F);
}

// A model made on a runner half found (the legs missing) fits no later frame;
// after regenerate_after_s lost it is made again, and the runner is tracked.
TEST(Tracker, AModelMadeOnAHalfFoundRunnerIsMadeAgain) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  TrackerConfig config = config_for(FacingChoice::kRight);
  config.generation_window_s = 0;  // made on the first frame, the half one
  ASSERT_TRUE(tracker.configure(config).is_ok());
  // The first frames: only the body down to the hips.
  int top = kHeight, bottom = 0;
  const ConstGrayView full = renderer.render(cycle_pose(0.0F, Facing::kRight));
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (full.at(x, y)) top = std::min(top, y), bottom = std::max(bottom, y);
  const std::vector<std::uint8_t> half = cut_below(full, top + (bottom - top) * 11 / 20);
  for (int f = 0; f < 3; ++f)
    ASSERT_TRUE(tracker.track({{half.data(), kWidth, kHeight, kWidth}, {}}).is_ok());
  ASSERT_TRUE(tracker.has_model());
  // Then the whole runner: refused at first, then tracked with a new model.
  const int regenerate = static_cast<int>(config.regenerate_after_s * config.fps);
  track_cycle(tracker, renderer, Facing::kRight, regenerate + 2 * config.reacquire_interval_frames);
  const Errors e = track_cycle(tracker, renderer, Facing::kRight, 60);
  EXPECT_GE(e.valid, 55);
  EXPECT_LT(e.thigh_shank_rms_deg, 5.0F);
}

// The same, but the segmenter now and then still gives the half runner (the
// legs cut off by shorts of the wall's grey: tune11-14). Re-acquired on those,
// the first model never stayed lost long enough to be made again; most
// silhouettes being unlike its area makes it again (resize_after_s).
// Measured: 251 of the last 255 whole frames valid; 0 without the rule.
int valid_after_an_intermittent_half_runner(float resize_after_s) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  TrackerConfig config = config_for(FacingChoice::kRight);
  config.resize_after_s = resize_after_s;
  config.generation_window_s = 0;  // made on the first frame, a half one
  if (!tracker.configure(config).is_ok()) return -1;
  const ConstGrayView first = renderer.render(cycle_pose(0.0F, Facing::kRight));
  int top = kHeight, bottom = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (first.at(x, y)) top = std::min(top, y), bottom = std::max(bottom, y);
  const int cut = top + (bottom - top) * 11 / 20;
  int valid = 0;
  for (int f = 0; f < 600; ++f) {
    const BodyPose truth = cycle_pose(static_cast<float>(f) * 1.4F / 120.0F, Facing::kRight);
    const ConstGrayView whole = renderer.render(truth);
    const std::vector<std::uint8_t> half = cut_below(whole, cut);
    const bool half_found = f < 3 || f % 40 < 6;  // six frames in forty
    const ConstGrayView seen =
        half_found ? ConstGrayView{half.data(), kWidth, kHeight, kWidth} : whole;
    Result<PoseEstimate> r = tracker.track({seen, {}});
    if (!r.is_ok()) return -1;
    if (f >= 300 && !half_found && r->valid) ++valid;
  }
  return valid;
}

TEST(Tracker, AModelMadeOnAHalfFoundRunnerIsMadeAgainThoughHalfFramesRecur) {
  const int with_rule = valid_after_an_intermittent_half_runner(0.5F);
  const int without = valid_after_an_intermittent_half_runner(0.0F);
  // 255 whole frames among the last 300.
  EXPECT_GE(with_rule, 230) << "without the rule: " << without;
  EXPECT_LT(without, 100);
}

// The runner half found on her first four frames, then whole: the model is
// made from a silhouette typical in area of the generation window (26 of its
// 30 are whole), so it has her stature, and she is tracked from the window's
// end. Made from the first frame (a window of 0), it has the stature of her
// upper half. Measured: stature 1.004 of the truth, 60 of 60 valid; from the
// first frame 0.571, 0.
struct GenerationOutcome {
  float stature_ratio = 0;  // generated stature / the truth model's
  int valid = 0;            // over the 60 frames after the window
};

GenerationOutcome generated_after_half_first_frames(float window_s) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  TrackerConfig config = config_for(FacingChoice::kRight);
  config.generation_window_s = window_s;
  config.resize_after_s = 0;  // the later rules off: only generation is measured
  config.regenerate_after_s = 0;
  GenerationOutcome out;
  if (!tracker.configure(config).is_ok()) return out;
  int top = kHeight, bottom = 0;
  const ConstGrayView first = renderer.render(cycle_pose(0.0F, Facing::kRight));
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (first.at(x, y)) top = std::min(top, y), bottom = std::max(bottom, y);
  const int cut = top + (bottom - top) * 11 / 20;
  const int window = static_cast<int>(0.25F * config.fps);
  for (int f = 0; f < window + 60; ++f) {
    const BodyPose truth = cycle_pose(static_cast<float>(f) * 1.4F / 120.0F, Facing::kRight);
    const ConstGrayView whole = renderer.render(truth);
    const std::vector<std::uint8_t> half = cut_below(whole, cut);
    const ConstGrayView seen = f < 4 ? ConstGrayView{half.data(), kWidth, kHeight, kWidth} : whole;
    Result<PoseEstimate> r = tracker.track({seen, {}});
    if (!r.is_ok()) return out;
    if (f >= window && r->valid) ++out.valid;
  }
  out.stature_ratio =
      tracker.generated_stature_px() / model_stature_px(truth_model(Facing::kRight));
  return out;
}

TEST(Tracker, AModelIsMadeFromASilhouetteTypicalOfItsWindow) {
  const GenerationOutcome windowed = generated_after_half_first_frames(0.25F);
  const GenerationOutcome first = generated_after_half_first_frames(0.0F);
  EXPECT_NEAR(windowed.stature_ratio, 1.0F, 0.06F);
  EXPECT_GE(windowed.valid, 55);
  EXPECT_LT(first.stature_ratio, 0.8F) << "from the first frame: valid " << first.valid;
  EXPECT_LT(first.valid, 30);
}

// A silhouette that keeps growing (the segmenter finding more of the runner
// frame by frame) is never typical of the window: the model is made all the
// same, one window after it closed, not never.
TEST(Tracker, AModelIsMadeOneWindowLateWhenNoSilhouetteIsTypical) {
  Renderer renderer(truth_model(Facing::kRight));
  Tracker tracker;
  TrackerConfig config = config_for(FacingChoice::kRight);
  config.generation_window_s = 0.25F;
  config.resize_after_s = 0;
  config.regenerate_after_s = 0;
  ASSERT_TRUE(tracker.configure(config).is_ok());
  const int window = static_cast<int>(config.generation_window_s * config.fps);
  const ConstGrayView whole = renderer.render(cycle_pose(0.0F, Facing::kRight));
  int top = kHeight, bottom = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (whole.at(x, y)) top = std::min(top, y), bottom = std::max(bottom, y);
  int made_at = -1;
  for (int f = 0; f < 3 * window && made_at < 0; ++f) {
    // From 45 % of her height down to all of it over two windows.
    const int cut =
        top + (bottom - top + 1) * (45 + 55 * std::min(f, 2 * window) / (2 * window)) / 100;
    const std::vector<std::uint8_t> part = cut_below(whole, cut);
    ASSERT_TRUE(tracker.track({{part.data(), kWidth, kHeight, kWidth}, {}}).is_ok());
    if (tracker.has_model()) made_at = f;
  }
  EXPECT_EQ(made_at, 2 * window);
}

TEST(Tracker, RefusesAGenerationWindowOutOfRange) {
  Tracker tracker;
  TrackerConfig config = config_for(FacingChoice::kRight);
  config.generation_window_s = -0.1F;
  EXPECT_EQ(tracker.configure(config).code(), StatusCode::kInvalidArgument);
  config.generation_window_s = 11.0F;
  EXPECT_EQ(tracker.configure(config).code(), StatusCode::kInvalidArgument);
  config.generation_window_s = 0.25F;
  EXPECT_TRUE(tracker.configure(config).is_ok());
}

}  // namespace
}  // namespace stridecam
