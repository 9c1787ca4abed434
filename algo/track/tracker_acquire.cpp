// Model generation and (re-)acquisition: a wide staged search with no prior,
// run once when the runner first appears and again after a loss.
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

#include "algo/body/proportional_model.hpp"
#include "algo/core/math_constants.hpp"
#include "algo/track/tracker.hpp"

namespace stridecam {
namespace {

// Facing costs closer than this fraction of the lower one are screened again:
// a true facing that loses a first screening loses it narrowly.
constexpr float kFacingRecheckMargin = 0.2F;
// Screenings of each facing behind the --facing check (screen_mirrored_facing).
constexpr int kFacingEvidenceTries = 3;
// typical_after_generation_window: a silhouette's area within this fraction
// of the window's median is typical.
constexpr float kTypicalAreaTolerance = 0.1F;

}  // namespace

void Tracker::refine(const SearchWindow& window, StageBudget budget, BodyPose* pose) {
  const BodyPose centre = *pose;
  search_.search_trunk(centre, window, budget, pose);
  for (int chain = 0; chain < 2; ++chain) {
    const BodyPose c = *pose;
    search_.search_leg(chain, c, window, budget, pose);
  }
}

float Tracker::acquire(BodyPose* pose) {
  return acquire_with({config_.acquisition_particles, config_.acquisition_iterations}, pose);
}

// A screening swarm now and then leaves a leg that is swung far back (around
// toe-off) in a wrong local fit, which takes frames to recover. One wide
// search of each leg over its range of motion (the lost-leg search) finds the
// better fit. Where it finds nothing better it leaves no trace: the random
// sequence is rewound, so the tracking that follows is the one without it.
void Tracker::recheck_legs(BodyPose* pose) {
  const float before = static_cast<float>(cost_.full_mismatch(*pose));
  float after = before;
  const std::uint64_t rng = search_.rng_state();
  wide_leg_search(pose, &after, {config_.recovery_particles, config_.recovery_iterations});
  if (!(after < before)) search_.reseed(rng);
}

float Tracker::acquire_with(StageBudget budget, BodyPose* pose) {
  const SilhouetteStats& s = cost_.silhouette_stats();
  // Start with the model's feet on the silhouette's lowest row and its trunk
  // centroid over the silhouette's centroid.
  BodyPose start;
  const Point2f pivot = cost_.trunk_pivot();
  float model_bottom = landmark(cost_.model(), Landmark::kRightHeel).y;
  start.tx_px = s.centroid_x - pivot.x;
  start.ty_px = static_cast<float>(s.rows.last) - model_bottom;
  *pose = start;
  search_.set_prior_px(0.0F);
  // No floor here: the first stage poses a straight-legged model, taller
  // than a running silhouette, and the floor would push its trunk up.
  cost_.set_floor(-1, 0);

  const SearchWindow wide = acquisition_window(config_.wide_window);
  search_.search_trunk(*pose, wide, budget, pose);
  const BodyPose wide_centre = *pose;
  search_.search_leg(0, wide_centre, wide, budget, pose);
  search_.search_leg(1, wide_centre, wide, budget, pose);
  return settle(budget, pose);
}

// A window of config_'s, for the current model.
SearchWindow Tracker::acquisition_window(const AcquisitionWindow& w) const {
  SearchWindow out;
  out.translation_px = w.translation_per_stature * model_stature_px(cost_.model());
  out.trunk_rad = w.trunk_deg * kRadPerDeg;
  out.pelvis_rad = w.pelvis_deg * kRadPerDeg;
  for (std::size_t k = 0; k < w.leg_deg.size(); ++k)
    out.leg_rad[k] = w.leg_deg[k] * kRadPerDeg;
  return out;
}

float Tracker::settle(StageBudget budget, BodyPose* pose) {
  search_.set_prior_px(0.0F);
  cost_.set_floor(-1, 0);
  const SearchWindow medium = acquisition_window(config_.medium_window);
  search_.search_trunk(*pose, medium, budget, pose);
  for (int pass = 0; pass < 2; ++pass) {
    for (int chain = 0; chain < 2; ++chain) {
      const BodyPose centre = *pose;
      search_.search_leg(chain, centre, medium, budget, pose);
    }
  }
  refine(acquisition_window(config_.fine_window), budget, pose);
  apply_floor();
  return static_cast<float>(cost_.full_mismatch(*pose));
}

// One candidate model (facing, stature) screened with the small budget:
// from scratch (a wide search), or from the pose *from of the current model,
// moved to keep the trunk's place. Kept in *best if it fits better.
float Tracker::screen_model(Facing facing, float stature_px, const BodyPose* from,
                            ModelCandidate* best) {
  const SilhouetteStats& s = cost_.silhouette_stats();
  const StageBudget screening{config_.screening_particles, config_.screening_iterations};
  ProportionalModelSpec spec;
  spec.stature_px = stature_px;
  spec.facing = facing;
  spec.floor_below_hip_px = {s.centroid_x, static_cast<float>(s.rows.last)};
  spec.width_px = config_.width_px;
  spec.height_px = config_.height_px;
  const Point2f old_pivot = cost_.trunk_pivot();
  cost_.set_model(proportional_body_model(spec));
  search_.set_model_geometry(cost_.model(), config_.range_of_motion);
  BodyPose pose;
  float c;
  if (from) {
    pose = *from;
    pose.tx_px += old_pivot.x - cost_.trunk_pivot().x;
    pose.ty_px += old_pivot.y - cost_.trunk_pivot().y;
    c = settle(screening, &pose);
  } else {
    c = acquire_with(screening, &pose);
  }
  if (!best->found || c < best->cost) *best = {true, c, cost_.model(), spec, pose};
  return c;
}

// Facing first, at the first scale: a mirrored model must bend its knees
// forwards to fit, which the range of motion forbids.
void Tracker::screen_facings(float stature_px, float scale, ModelCandidate* best) {
  Facing facings[2] = {Facing::kRight, Facing::kLeft};
  int facing_count = 2;
  if (config_.facing == FacingChoice::kLeft) facings[0] = Facing::kLeft;
  if (config_.facing != FacingChoice::kAuto) facing_count = 1;
  // Once the belt has shown which way the runner faces, only that way.
  const std::optional<Facing> belt =
      config_.facing == FacingChoice::kAuto ? belt_.facing() : std::nullopt;
  if (belt) {
    facings[0] = *belt;
    facing_count = 1;
  }
  float facing_cost[2] = {0, 0};
  for (int f = 0; f < facing_count; ++f)
    facing_cost[f] = screen_model(facings[f], stature_px * scale, nullptr, best);
  if (facing_count == 1 && !belt)
    screen_mirrored_facing(facings[0], stature_px * scale, facing_cost[0]);
  // A screening swarm now and then misses the pose, and the mirrored model
  // wins. A close call is screened once more; each facing keeps its better
  // fit (both are screened again: the winner's second try also gives the
  // scales a better pose to start from).
  if (facing_count == 2 && std::abs(facing_cost[0] - facing_cost[1]) <
                               kFacingRecheckMargin * std::min(facing_cost[0], facing_cost[1])) {
    for (int f = 0; f < facing_count; ++f)
      screen_model(facings[f], stature_px * scale, nullptr, best);
  }
}

// The given facing's mirror, screened like it and kept out of *best; the
// random sequence rewound, so the tracking that follows is unchanged. A
// screening swarm now and then misses the pose, so both facings are
// screened kFacingEvidenceTries times and each keeps its best fit.
void Tracker::screen_mirrored_facing(Facing given, float stature_px, float given_cost) {
  const std::uint64_t rng = search_.rng_state();
  const Facing mirror = given == Facing::kRight ? Facing::kLeft : Facing::kRight;
  ModelCandidate unused;
  float mirrored_cost = screen_model(mirror, stature_px, nullptr, &unused);
  for (int k = 1; k < kFacingEvidenceTries; ++k) {
    given_cost = std::min(given_cost, screen_model(given, stature_px, nullptr, &unused));
    mirrored_cost = std::min(mirrored_cost, screen_model(mirror, stature_px, nullptr, &unused));
  }
  search_.reseed(rng);
  facing_evidence_ = {true, given, given_cost, mirrored_cost};
}

// Candidates (facing x scale) are screened with a small budget; only the
// winner gets the full budget. Each facing is screened from scratch (a wide
// search); the other scales start from the winning facing's pose and skip
// the wide stage, so scales differ by their fit rather than by their luck (as
// in the stature calibration).
bool Tracker::generate_model() {
  const SilhouetteStats& s = cost_.silhouette_stats();
  const float silhouette_height = static_cast<float>(s.rows.last - s.rows.first);
  const bool stature_known = config_.subject_height_m > 0 && config_.pixels_per_metre > 0;
  const float stature = stature_known ? config_.subject_height_m * config_.pixels_per_metre
                                      : silhouette_height * kRunningHeightToStature;
  const std::span<const float> scales =
      stature_known ? std::span<const float>(config_.known_stature_scales)
                    : std::span<const float>(config_.guessed_stature_scales);
  ModelCandidate best;
  screen_facings(stature, scales[0], &best);
  const BodyModel facing_model = best.model;
  const BodyPose facing_pose = best.pose;
  for (std::size_t k = 1; k < scales.size(); ++k) {
    cost_.set_model(facing_model);  // the start pose is relative to its pivot
    screen_model(facing_model.facing, stature * scales[k], &facing_pose, &best);
  }
  cost_.set_model(best.model);
  model_spec_ = best.spec;
  search_.set_model_geometry(cost_.model(), config_.range_of_motion);
  BodyPose refined = best.pose;
  BodyPose pose = best.pose;
  if (settle({config_.acquisition_particles, config_.acquisition_iterations}, &refined) <=
      best.cost)
    pose = refined;
  recheck_legs(&pose);
  previous_ = pose;
  state_ = TrackState::kTracking;
  history_ = 0;
  return true;
}

// The window opens on the first silhouette shaped like a runner and holds
// generation_window_s of them; the model is then made from the first later
// one whose area is within kTypicalAreaTolerance of the window's median, or,
// after as long again, from the next one. The first silhouettes of a runner
// half found (legs lost against shorts of the wall's grey) are not typical
// of her; neither is a rare whole one where the segmenter usually finds a
// part (tune8-14: a model made from the window's largest fitted 2 % of
// frames).
bool Tracker::typical_after_generation_window(std::int64_t index) {
  const std::uint32_t area = cost_.silhouette_stats().area_px;
  const auto frames = static_cast<std::int64_t>(config_.generation_window_s * config_.fps);
  if (frames <= 1) return true;
  if (window_since_ < 0) {
    window_since_ = index;
    window_count_ = 0;
    window_median_px_ = 0;
  }
  if (index - window_since_ < frames) {
    if (static_cast<std::size_t>(window_count_) < window_areas_.size())
      window_areas_[static_cast<std::size_t>(window_count_++)] = area;
    return false;
  }
  if (window_median_px_ == 0) {
    const auto middle = window_areas_.begin() + window_count_ / 2;
    std::nth_element(window_areas_.begin(), middle, window_areas_.begin() + window_count_);
    window_median_px_ = *middle;
  }
  const float off = std::abs(static_cast<float>(area) - static_cast<float>(window_median_px_));
  return off <= kTypicalAreaTolerance * static_cast<float>(window_median_px_) ||
         index - window_since_ >= 2 * frames;
}

}  // namespace stridecam
