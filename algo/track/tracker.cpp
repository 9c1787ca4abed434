#include "algo/track/tracker.hpp"

#include <cmath>
#include <optional>

#include "algo/body/proportional_model.hpp"
#include "algo/core/math_constants.hpp"
#include "algo/track/contract_angles.hpp"
#include "algo/track/fit_quality.hpp"

namespace stridecam {
namespace {

// forget_a_model_of_another_size: the running share of silhouettes outside
// the reference's area range above which the model is made again.
constexpr float kUnlikeAreaShare = 0.8F;

float abs_f(float x) {
  return x < 0 ? -x : x;
}

// A stage's budget at `fps`: particles and iterations + 1 each times
// sqrt(120 / fps), the ratio held within [1, 2] (TrackerConfig::
// budget_per_frame_period).
StageBudget for_frame_period(int particles, int iterations, float fps, bool scale) {
  if (!scale || particles <= 0) return {particles, iterations};
  float ratio = 120.0F / fps;
  ratio = ratio < 1.0F ? 1.0F : (ratio > 2.0F ? 2.0F : ratio);
  const float k = std::sqrt(ratio);
  int p = static_cast<int>(std::lround(static_cast<float>(particles) * k));
  p = p > kSwarmMaxParticles ? kSwarmMaxParticles : p;
  return {p, static_cast<int>(std::lround(static_cast<float>(iterations + 1) * k)) - 1};
}

}  // namespace

Status Tracker::configure(const TrackerConfig& config) {
  if (config.fps <= 0 || config.particles < 2 || config.particles > kSwarmMaxParticles ||
      config.acquisition_particles < 2 || config.acquisition_particles > kSwarmMaxParticles ||
      config.screening_particles < 2 || config.screening_particles > kSwarmMaxParticles ||
      config.screening_iterations < 0 || config.iterations < 0 ||
      config.acquisition_iterations < 0 || config.leg_passes < 1 ||
      (config.foot_particles != 0 &&
       (config.foot_particles < 2 || config.foot_particles > kSwarmMaxParticles)) ||
      config.foot_iterations < 0 || !(config.ankle_slack_fraction >= 0) ||
      !(config.ankle_slack_window_fraction >= 0)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "tracker: fps must be > 0, particles 2..%d per stage (0 for no foot "
                         "stage) and the ankle slack >= 0",
                         kSwarmMaxParticles);
  }
  STRIDECAM_RETURN_IF_ERROR(cost_.configure(config.width_px, config.height_px));
  STRIDECAM_RETURN_IF_ERROR(identity_.configure(config.width_px, config.height_px, config.fps,
                                                config.leg_identity_memory_s,
                                                config.leg_identity_shading_weight));
  if (config.calibration_frames < 0 || config.calibration_interval_frames < 1 ||
      (config.calibration_frames > 0 &&
       (config.calibration_particles < 2 || config.calibration_particles > kSwarmMaxParticles ||
        config.calibration_iterations < 0))) {
    return Status::error(StatusCode::kInvalidArgument,
                         "tracker: calibration needs frames >= 0, an interval >= 1 and 2..%d "
                         "particles",
                         kSwarmMaxParticles);
  }
  if (!(config.generation_window_s >= 0) || config.generation_window_s > 10.0F) {
    return Status::error(StatusCode::kInvalidArgument,
                         "tracker: the generation window must be 0 to 10 s");
  }
  window_areas_.assign(
      static_cast<std::size_t>(std::max(1.0F, config.generation_window_s * config.fps)), 0);
  const std::size_t words = BitMaskView::words_for(config.width_px, config.height_px);
  kept_words_.assign(words * static_cast<std::size_t>(config.calibration_frames + 1), 0);
  kept_poses_.assign(static_cast<std::size_t>(config.calibration_frames), BodyPose{});
  config_ = config;
  // The belt carries a stance foot at up to ~7 m/s, a runner fills at most
  // the frame's height (~1.5 m of it): 4.7 heights a second. A quarter of the
  // frame's height travelled over a quarter of a second of steps decides.
  const auto height = static_cast<float>(config.height_px);
  belt_.configure(4.7F * height / config.fps, 0.25F * height,
                  std::max(1, static_cast<int>(0.25F * config.fps)));
  const bool scale = config.budget_per_frame_period;
  trunk_budget_ =
      for_frame_period(config.trunk_particles, config.trunk_iterations, config.fps, scale);
  leg_budget_ = for_frame_period(config.particles, config.iterations, config.fps, scale);
  foot_budget_ = for_frame_period(config.foot_particles, config.foot_iterations, config.fps, scale);
  configured_ = true;
  model_given_ = false;
  reset();
  return Status::ok();
}

Status Tracker::set_model(const BodyModel& model) {
  if (!configured_) return Status::error(StatusCode::kFailedPrecondition, "tracker not configured");
  if (!is_well_formed(model)) {
    return Status::error(StatusCode::kInvalidArgument, "body model is not well formed");
  }
  const float factor = static_cast<float>(config_.width_px) / static_cast<float>(model.width_px);
  cost_.set_model(scaled(model, factor, config_.width_px, config_.height_px));
  search_.set_model_geometry(cost_.model(), config_.range_of_motion);
  model_given_ = true;
  reset();
  return Status::ok();
}

void Tracker::reset() {
  state_ = model_given_ ? TrackState::kLost : TrackState::kNoModel;
  history_ = 0;
  frame_index_ = 0;
  lost_since_ = 0;
  unlike_area_rate_ = 0;
  reference_area_px_ = 0;
  typical_mismatch_ = -1;
  typical_deficit_px_ = -1;
  floor_row_ = -1;
  belt_.reset();
  calibrated_ = false;
  facing_evidence_ = {};
  kept_ = 0;
  tracked_since_model_ = 0;
  window_since_ = -1;
  identity_.reset();
  search_.reseed(config_.seed);
  search_.set_rotation_limit(config_.rotation_limit_deg * kRadPerDeg);
  search_.set_overlap_weight(config_.leg_overlap_weight);
}

void Tracker::update_floor() {
  const SilhouetteStats& s = cost_.silhouette_stats();
  if (s.area_px > 0 && !s.rows.empty()) {
    const auto bottom = static_cast<float>(s.rows.last - 1);
    const float released = floor_row_ - config_.floor_release_px_per_s / config_.fps;
    floor_row_ = bottom > released ? bottom : released;
  }
  apply_floor();
}

void Tracker::apply_floor() {
  const int row = floor_row_ < 0 ? -1 : static_cast<int>(floor_row_ + 0.5F);
  cost_.set_floor(row,
                  config_.floor_weight > 0 ? static_cast<std::uint32_t>(config_.floor_weight) : 0U);
}

bool Tracker::silhouette_plausible() const {
  const SilhouetteStats& s = cost_.silhouette_stats();
  if (s.area_px < 64 || s.rows.empty()) return false;
  // A runner cut by the frame's left/right edge or top is not measurable.
  if (s.x_first <= 0 || s.x_last >= config_.width_px - 1 || s.rows.first <= 0) return false;
  return area_like_reference();
}

bool Tracker::area_like_reference() const {
  if (!(reference_area_px_ > 0)) return true;
  const float ratio = static_cast<float>(cost_.silhouette_stats().area_px) / reference_area_px_;
  return ratio >= config_.min_area_ratio && ratio <= config_.max_area_ratio;
}

// A generated model whose reference area most silhouettes leave for a while
// was made from a silhouette unlike the runner's (the trunk alone, the legs
// cut off by shorts of the wall's grey: tune11-14), and is made again.
void Tracker::forget_a_model_of_another_size() {
  if (model_given_ || state_ == TrackState::kNoModel || !(config_.resize_after_s > 0)) return;
  const SilhouetteStats& s = cost_.silhouette_stats();
  if (s.area_px < 64) return;
  const float rate = 1.0F / std::max(1.0F, 0.5F * config_.resize_after_s * config_.fps);
  const float unlike = area_like_reference() ? 0.0F : 1.0F;
  unlike_area_rate_ += rate * (unlike - unlike_area_rate_);
  if (unlike_area_rate_ > kUnlikeAreaShare) forget_model();
}

// A generated model lost for config_.regenerate_after_s is dropped and made
// again from the next silhouette shaped like a runner: a first fit on a bad
// silhouette (a shadow, an encoder artefact, a runner half found) must not
// leave every later frame refused. A model given by the caller is kept.
void Tracker::forget_a_model_that_fits_nothing(std::int64_t index) {
  if (model_given_ || state_ != TrackState::kLost || !(config_.regenerate_after_s > 0)) return;
  const auto stuck_frames = static_cast<std::int64_t>(config_.regenerate_after_s * config_.fps);
  if (index - lost_since_ < std::max<std::int64_t>(1, stuck_frames)) return;
  forget_model();
}

// A generated model facing against the belt's travel (BeltDirection) is
// dropped and made again, facing the belt's way: the screening's choice of
// facing is a close call on a side view, the belt's travel is not.
void Tracker::forget_a_model_facing_the_wrong_way() {
  if (model_given_ || state_ == TrackState::kNoModel || config_.facing != FacingChoice::kAuto)
    return;
  const std::optional<Facing> belt = belt_.facing();
  if (belt && *belt != cost_.model().facing) forget_model();
}

void Tracker::forget_model() {
  state_ = TrackState::kNoModel;
  unlike_area_rate_ = 0;
  history_ = 0;
  reference_area_px_ = 0;
  typical_mismatch_ = -1;
  typical_deficit_px_ = -1;
  calibrated_ = false;
  kept_ = 0;
  tracked_since_model_ = 0;
  window_since_ = -1;
  identity_.reset();
}

bool Tracker::shaped_like_a_runner() const {
  const SilhouetteStats& s = cost_.silhouette_stats();
  const auto height = static_cast<float>(s.rows.last - s.rows.first + 1);
  const auto width = static_cast<float>(s.x_last - s.x_first + 1);
  return height >= config_.min_generation_height_fraction * static_cast<float>(config_.height_px) &&
         height > config_.min_generation_aspect * width;
}

SearchWindow Tracker::window_for(const BodyPose& centre) const {
  const float rate = 120.0F / config_.fps;
  const float gain = config_.velocity_window_gain;
  SearchWindow w;
  const bool moving = history_ >= 2;
  auto speed = [&](int i) {
    return moving ? abs_f(previous_.rotation_rad[i] - before_previous_.rotation_rad[i]) : 0.0F;
  };
  const float t_speed = moving ? abs_f(previous_.tx_px - before_previous_.tx_px) +
                                     abs_f(previous_.ty_px - before_previous_.ty_px)
                               : 0.0F;
  w.translation_px = config_.translation_window_px * rate + gain * t_speed;
  w.trunk_rad = config_.trunk_window_deg * kRadPerDeg * rate + gain * speed(0);
  // The pelvis is searched relative to the trunk: widen by its relative speed.
  const int trunk = index_of(BodySegment::kTrunk);
  const int pelvis = index_of(BodySegment::kPelvis);
  auto tilt = [&](const BodyPose& p) { return p.rotation_rad[pelvis] - p.rotation_rad[trunk]; };
  const float pelvis_speed = moving ? abs_f(tilt(previous_) - tilt(before_previous_)) : 0.0F;
  w.pelvis_rad = config_.pelvis_window_deg * kRadPerDeg * rate + gain * pelvis_speed;
  const float leg_deg[3] = {config_.thigh_window_deg, config_.shank_window_deg,
                            config_.foot_window_deg};
  for (int k = 0; k < 3; ++k) {
    const float s = speed(index_of(kLegChain[0][k])) > speed(index_of(kLegChain[1][k]))
                        ? speed(index_of(kLegChain[0][k]))
                        : speed(index_of(kLegChain[1][k]));
    w.leg_rad[k] = leg_deg[k] * kRadPerDeg * rate + gain * s;
  }
  (void)centre;
  w.ankle_slack_px = config_.ankle_slack_window_fraction * model_stature_px(cost_.model()) * rate;
  return w;
}

BodyPose Tracker::predicted_pose() const {
  if (history_ < 2) return previous_;
  const float k = config_.velocity_damping;
  BodyPose p = previous_;
  p.tx_px += k * (previous_.tx_px - before_previous_.tx_px);
  p.ty_px += k * (previous_.ty_px - before_previous_.ty_px);
  for (int i = 0; i < kBodySegmentCount; ++i) {
    p.rotation_rad[i] += k * (previous_.rotation_rad[i] - before_previous_.rotation_rad[i]);
  }
  return p;
}

void Tracker::track_one_frame(BodyPose* pose) {
  const BodyPose centre = predicted_pose();
  const SearchWindow window = window_for(centre);
  search_.set_prior_px(config_.prior_px);
  *pose = centre;
  search_.search_trunk(centre, window, trunk_budget_, pose);
  for (int pass = 0; pass < config_.leg_passes; ++pass) {
    for (int chain = 0; chain < 2; ++chain)
      search_.search_leg(chain, centre, window, leg_budget_, pose);
  }
  if (foot_budget_.particles > 0) {
    search_.set_ankle_slack_limit(config_.ankle_slack_fraction * model_stature_px(cost_.model()));
    for (int chain = 0; chain < 2; ++chain)
      search_.search_foot(chain, centre, window, foot_budget_, pose);
  }
  if (!recover_lost_leg(pose)) search_a_leg_over_its_range(pose);
  if (config_.continuity_swap_check && history_ >= 2 &&
      LegIdentityResolver::prefers_swap(*pose, centre)) {
    *pose = with_legs_swapped(*pose);
  }
}

bool Tracker::recover_lost_leg(BodyPose* pose) {
  // Where the legs cross, one chain can latch onto the other leg and follow
  // it away: the silhouette's real leg is then left uncovered. Seen as a
  // jump in uncovered pixels below the hips, each chain gets a wide search
  // inside the range of motion and the better result is kept.
  const float full = static_cast<float>(cost_.full_mismatch(*pose));
  const auto deficit = static_cast<float>(cost_.uncovered_from_row(hip_row(*pose)));
  const bool lost =
      typical_deficit_px_ >= 0 &&
      deficit > config_.lost_leg_factor * typical_deficit_px_ + config_.lost_leg_margin_px;
  if (!lost) {
    typical_deficit_px_ = typical_deficit_px_ < 0
                              ? deficit
                              : typical_deficit_px_ + 0.05F * (deficit - typical_deficit_px_);
    return false;
  }
  float cost = full;
  wide_leg_search(pose, &cost, {config_.recovery_particles, config_.recovery_iterations});
  ++recoveries_;
  return true;
}

// TrackerConfig::range_search_interval_frames: one leg in turn, now and then.
void Tracker::search_a_leg_over_its_range(BodyPose* pose) {
  if (config_.range_search_interval_frames <= 0) return;
  const auto interval = std::max<std::int64_t>(
      1,
      std::lround(static_cast<float>(config_.range_search_interval_frames) * config_.fps / 120.0F));
  if (frame_index_ % interval != 0) return;
  float cost = static_cast<float>(cost_.full_mismatch(*pose));
  const int chain = static_cast<int>((frame_index_ / interval) % 2);
  const float min_gain =
      config_.range_search_min_gain * static_cast<float>(cost_.silhouette_stats().area_px);
  wide_leg_search(pose, &cost, {config_.range_search_particles, config_.range_search_iterations},
                  chain, min_gain);
}

int Tracker::hip_row(const BodyPose& pose) const {
  const SegmentTransforms t = segment_transforms(cost_.model(), cost_.trunk_pivot(), pose);
  return static_cast<int>(
      t[index_of(BodySegment::kPelvis)].apply(landmark(cost_.model(), Landmark::kRightHip)).y);
}

void Tracker::wide_leg_search(BodyPose* pose, float* cost, StageBudget budget, int only_chain,
                              float min_gain_px) {
  SearchWindow wide;
  wide.leg_rad = {2.6F, 2.8F, 1.8F};  // the range of motion bounds
  search_.set_prior_px(0.0F);
  BodyPose best = *pose;
  float best_cost = *cost;
  for (int chain = 0; chain < 2; ++chain) {
    if (only_chain >= 0 && chain != only_chain) continue;
    BodyPose trial = *pose;
    search_.search_leg(chain, *pose, wide, budget, &trial);
    const float c = static_cast<float>(cost_.full_mismatch(trial));
    if (c < best_cost) {
      best_cost = c;
      best = trial;
    }
  }
  search_.set_prior_px(config_.prior_px);
  if (!(best_cost < *cost - min_gain_px)) return;
  *pose = best;
  *cost = best_cost;
}

float Tracker::fit_of_drawn(const BodyPose& pose) const {
  const int hips = hip_row(pose);
  const Overlap legs = cost_.overlap_in_rows(hips, config_.height_px);
  return fit_quality(cost_.overlap_in_rows(0, hips) + legs, legs);
}

PoseEstimate Tracker::make_estimate(const BodyPose& pose, bool valid, float mismatch_fraction,
                                    float fit) {
  PoseEstimate e;
  e.state = state_;
  e.valid = valid;
  e.mismatch_fraction = mismatch_fraction;
  e.fit = fit;
  e.cost_evaluations = search_.evaluations();
  if (!valid) return e;
  e.pose = pose;
  e.landmarks = landmarks_of(pose);
  const Facing facing = cost_.model().facing;
  e.right_is_model_right = (identity_.near_chain() == 0) == (facing == Facing::kRight);
  e.sides_decided = identity_.decided();
  e.near_chain = identity_.near_chain();
  e.side_vote = identity_.last_vote();
  e.angles = contract_segment_angles(e.landmarks, facing, e.right_is_model_right);
  e.joints = joint_angles_from(e.angles);
  return e;
}

LegLabelFrame leg_label_frame_of(const PoseEstimate& e) {
  LegLabelFrame f;
  f.tracked = e.state == TrackState::kTracking;
  f.posed = e.valid;
  for (int c = 0; c < 2; ++c)
    f.thigh_rad[c] = e.pose.rotation_rad[index_of(kLegChain[c][0])];
  f.vote = e.side_vote;
  f.live_near_chain = static_cast<std::uint8_t>(e.near_chain);
  return f;
}

std::array<Point2f, kLandmarkCount> Tracker::landmarks_of(const BodyPose& pose) const {
  return posed_landmarks(cost_.model(),
                         segment_transforms(cost_.model(), cost_.trunk_pivot(), pose));
}

bool Tracker::within_range_of_motion(const BodyPose& pose) const {
  const SegmentAngles a = contract_segment_angles(landmarks_of(pose), cost_.model().facing, true);
  return stridecam::within_range_of_motion(joint_angles_from(a), config_.range_of_motion);
}

// The silhouette into the cost function: the segmenter's bits when they fit.
void Tracker::load_silhouette(const SilhouetteFrame& frame) {
  const BitMaskView& bits = frame.silhouette_bits;
  if (bits.words != nullptr && bits.width == config_.width_px && bits.height == config_.height_px &&
      bits.words_per_row == BitMaskView::words_per_row_for(config_.width_px)) {
    cost_.set_silhouette_bits(bits);
  } else {
    cost_.set_silhouette(frame.silhouette);
  }
}

// This frame's pose as the state says: a new model, a tracked frame, or now
// and then while lost a new acquisition. False: no pose this frame.
bool Tracker::register_frame(std::int64_t index, BodyPose* pose) {
  forget_a_model_that_fits_nothing(index);
  forget_a_model_of_another_size();
  forget_a_model_facing_the_wrong_way();
  if (!silhouette_plausible()) return false;  // nothing to register
  if (state_ == TrackState::kNoModel) {
    if (!shaped_like_a_runner() || !typical_after_generation_window(index) || !generate_model())
      return false;
    *pose = previous_;
    reference_area_px_ = static_cast<float>(cost_.silhouette_stats().area_px);
    return true;
  }
  if (state_ == TrackState::kTracking) {
    track_one_frame(pose);
    return true;
  }
  if ((index - lost_since_) % config_.reacquire_interval_frames != 0) return false;
  acquire(pose);
  recheck_legs(pose);
  return true;
}

// A registered pose kept: the running statistics, the stature calibration
// and the pose history move on.
void Tracker::keep_pose(float fraction, ConstGrayView luma, BodyPose* pose) {
  if (state_ != TrackState::kTracking) {
    state_ = TrackState::kTracking;
    history_ = 0;
  }
  if (reference_area_px_ <= 0)
    reference_area_px_ = static_cast<float>(cost_.silhouette_stats().area_px);
  typical_mismatch_ =
      typical_mismatch_ < 0 ? fraction : typical_mismatch_ + 0.05F * (fraction - typical_mismatch_);
  if (!model_given_ && !calibrated_ && config_.calibration_frames > 0) {
    keep_for_calibration(*pose);
    if (kept_ == config_.calibration_frames) calibrate_stature(pose);
  }
  before_previous_ = previous_;
  previous_ = *pose;
  if (history_ < 2) ++history_;
  identity_.observe(cost_, *pose, luma);
}

Result<PoseEstimate> Tracker::track(const SilhouetteFrame& frame) {
  if (!configured_) return Status::error(StatusCode::kFailedPrecondition, "tracker not configured");
  if (!frame.silhouette.same_size(config_.width_px, config_.height_px)) {
    return Status::error(
        StatusCode::kInvalidArgument, "silhouette is %dx%d, the tracker is configured for %dx%d",
        frame.silhouette.width, frame.silhouette.height, config_.width_px, config_.height_px);
  }
  search_.reset_evaluations();
  load_silhouette(frame);
  const std::int64_t index = frame_index_++;
  const SilhouetteStats& stats = cost_.silhouette_stats();
  update_floor();
  belt_.observe(cost_.silhouette_bits(), stats.rows, floor_row_);
  BodyPose pose;
  bool registered = register_frame(index, &pose);
  float fraction = 1.0F;
  float fit = 0.0F;
  if (registered) {
    fraction = static_cast<float>(cost_.full_mismatch(pose)) /
               static_cast<float>(stats.area_px > 0 ? stats.area_px : 1);
    fit = fit_of_drawn(pose);
    const float limit = typical_mismatch_ < 0 ? config_.max_mismatch_fraction
                                              : typical_mismatch_ + config_.mismatch_rise;
    registered = fraction <= limit && fraction <= config_.max_mismatch_fraction;
    // The last guard: an impossible pose is refused, not output or clamped.
    if (registered && !within_range_of_motion(pose)) {
      ++out_of_range_frames_;
      registered = false;
    }
  }
  if (!registered) {
    if (state_ == TrackState::kTracking) {
      state_ = TrackState::kLost;
      lost_since_ = index + 1;
      history_ = 0;
    }
    belt_.no_pose();
    return make_estimate(pose, false, fraction, 0.0F);
  }
  keep_pose(fraction, frame.luma, &pose);
  // Too poor a fit to trust the angles, not enough to call the runner lost
  // (the mismatch rule above does that): tracked from, not output.
  PoseEstimate e = make_estimate(pose, fit >= config_.min_fit, fraction, fit);
  // Every registered pose's ankles go to the belt's second cue, output or not.
  const std::array<Point2f, kLandmarkCount> at = e.valid ? e.landmarks : landmarks_of(pose);
  belt_.observe_ankles(at[index_of(Landmark::kRightAnkle)], at[index_of(Landmark::kLeftAnkle)]);
  return e;
}

}  // namespace stridecam
