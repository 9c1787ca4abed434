// Scale calibration. Model generation picks the stature from one silhouette
// (four candidate scales, a small search each), and one frame can mislead it:
// a model a few percent too tall puts its ankles inside the shoes and tilts
// both feet. After generation a
// stride of tracked frames is kept, and the stature is fitted to all of them
// at once: each candidate re-poses every kept frame with a small search from
// its tracked pose (the same seed for every candidate, so candidates differ
// by their fit, not by their luck) and the summed mismatch decides.
// Segment lengths were tried the same way (thigh, shank); the summed
// mismatch did not point at the runner's true proportions consistently, so
// only the scale is fitted.
#include "algo/track/tracker.hpp"

#include "algo/core/math_constants.hpp"

namespace stridecam {
namespace {

// Candidate statures, relative to the generated one: a coarse pass, then a
// fine pass around the best (larger steps were never chosen).
constexpr float kCoarseSteps[] = {-0.03F, 0.03F};
constexpr float kFineSteps[] = {-0.015F, 0.015F};

}  // namespace

void Tracker::keep_for_calibration(const BodyPose& pose) {
  const float scaled =
      static_cast<float>(config_.calibration_interval_frames) * config_.fps / 120.0F;
  const std::int64_t interval = scaled < 1.5F ? 1 : static_cast<std::int64_t>(scaled + 0.5F);
  if (tracked_since_model_++ % interval != 0) return;
  const BitMaskView& now = cost_.silhouette_bits();
  const std::size_t words = now.word_count();
  std::uint64_t* slot = kept_words_.data() + static_cast<std::size_t>(kept_) * words;
  for (std::size_t i = 0; i < words; ++i)
    slot[i] = now.words[i];
  kept_poses_[static_cast<std::size_t>(kept_)] = pose;
  ++kept_;
}

SearchWindow Tracker::calibration_window() {
  SearchWindow w;
  w.translation_px = 4.0F;
  w.trunk_rad = 3.0F * kRadPerDeg;
  w.pelvis_rad = 0.0F;
  w.leg_rad = {6.0F * kRadPerDeg, 8.0F * kRadPerDeg, 10.0F * kRadPerDeg};
  return w;
}

float Tracker::calibration_mismatch(const ProportionalModelSpec& spec,
                                    const BodyModel& tracked_with) {
  const Point2f old_pivot = trunk_centroid(tracked_with);
  cost_.set_model(proportional_body_model(spec));
  search_.set_model_geometry(cost_.model(), config_.range_of_motion);
  const Point2f new_pivot = cost_.trunk_pivot();
  search_.reseed(config_.seed);
  const StageBudget budget{config_.calibration_particles, config_.calibration_iterations};
  const std::size_t words = BitMaskView::words_for(config_.width_px, config_.height_px);
  BitMaskView view = cost_.silhouette_bits();
  float total = 0;
  for (int k = 0; k < kept_; ++k) {
    view.words = kept_words_.data() + static_cast<std::size_t>(k) * words;
    cost_.set_silhouette_bits(view);
    // The trunk keeps its place in the image: same centroid.
    BodyPose p = kept_poses_[static_cast<std::size_t>(k)];
    p.tx_px += old_pivot.x - new_pivot.x;
    p.ty_px += old_pivot.y - new_pivot.y;
    refine(calibration_window(), budget, &p);
    total += static_cast<float>(cost_.full_mismatch(p));
  }
  return total;
}

void Tracker::calibrate_stature(BodyPose* pose) {
  calibrated_ = true;
  const BodyModel tracked_with = cost_.model();
  const std::size_t words = BitMaskView::words_for(config_.width_px, config_.height_px);
  // The current frame's silhouette, to restore afterwards.
  std::uint64_t* current = kept_words_.data() + static_cast<std::size_t>(kept_) * words;
  const BitMaskView now = cost_.silhouette_bits();
  for (std::size_t i = 0; i < words; ++i)
    current[i] = now.words[i];
  search_.set_prior_px(0.0F);

  const float generated = model_spec_.stature_px;
  ProportionalModelSpec trial = model_spec_;
  float best_scale = 1.0F;
  float best_cost = calibration_mismatch(trial, tracked_with);
  auto try_scale = [&](float scale) {
    trial.stature_px = generated * scale;
    const float c = calibration_mismatch(trial, tracked_with);
    if (c < best_cost) {
      best_cost = c;
      best_scale = scale;
    }
  };
  for (const float step : kCoarseSteps)
    try_scale(1.0F + step);
  const float coarse = best_scale;
  for (const float step : kFineSteps)
    try_scale(coarse + step);

  // Carry on with the fitted model from the current frame's pose.
  const Point2f old_pivot = trunk_centroid(tracked_with);
  model_spec_.stature_px = generated * best_scale;
  cost_.set_model(proportional_body_model(model_spec_));
  search_.set_model_geometry(cost_.model(), config_.range_of_motion);
  BitMaskView view = now;
  view.words = current;
  cost_.set_silhouette_bits(view);
  const Point2f shift{old_pivot.x - cost_.trunk_pivot().x, old_pivot.y - cost_.trunk_pivot().y};
  for (BodyPose* p : {pose, &previous_, &before_previous_}) {
    p->tx_px += shift.x;
    p->ty_px += shift.y;
  }
  refine(calibration_window(), {config_.particles, config_.iterations}, pose);
  search_.set_prior_px(config_.prior_px);
}

}  // namespace stridecam
