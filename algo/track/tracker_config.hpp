// Everything the tracker can be told. Budgets are per stage: a frame runs
// one trunk stage and `leg_passes` x 2 leg stages, each `particles` x
// (`iterations` + 1) cost evaluations (the trunk stage has its own budget):
// 8 x 5 + 2 x 10 x 7 = 180 by default.
#pragma once

#include <cstdint>

namespace stridecam {

enum class FacingChoice : std::uint8_t { kAuto, kRight, kLeft };

struct TrackerConfig {
  int width_px = 320;  // processing resolution of the silhouettes
  int height_px = 180;
  float fps = 120.0F;
  FacingChoice facing = FacingChoice::kAuto;
  // Stature for the generated model: both known gives it in pixels; else the
  // first silhouette's height does.
  float subject_height_m = 0.0F;
  float pixels_per_metre = 0.0F;  // at the processing resolution

  // Per-frame budget (the default fits the 120 fps instruction budget).
  int particles = 10;
  int iterations = 6;
  // The trunk stage draws the whole body per evaluation (~2x a leg
  // evaluation) and moves least between frames: a smaller swarm.
  int trunk_particles = 8;
  int trunk_iterations = 4;
  int leg_passes = 1;  // 2 measured no better on nominal (r_min 0.954 vs 0.949) at 1.7x the cost
  std::uint64_t seed = 1;

  // Temporal prior: cost pixels for a deviation of one window half-width
  // (on top of the window around the prediction). Measured on the nominal
  // clip (truth masks): 0 gave r_min 0.86 / 1 swap, 0.5-3 gave 2-5 swaps.
  float prior_px = 0.0F;
  // Search half-widths per frame at 120 fps (scaled by 120 / fps), widened by
  // `velocity_window_gain` x the predicted per-frame change.
  float translation_window_px = 2.5F;
  float trunk_window_deg = 2.5F;
  float pelvis_window_deg = 2.0F;  // relative to the trunk
  float thigh_window_deg = 5.0F;
  float shank_window_deg = 7.0F;
  float foot_window_deg = 9.0F;
  float velocity_window_gain = 0.5F;
  float velocity_damping = 0.85F;  // constant-velocity prediction, damped
  // The paper's continuity rule (section 2.5) applied after registration:
  // exchange the legs when that fits the predicted angles clearly better.
  bool continuity_swap_check = true;
  // Absolute rotation bounds from the reference pose (running range of motion).
  float rotation_limit_deg = 120.0F;

  // Cost per pixel where the two legs overlap (see PoseSearch).
  float leg_overlap_weight = 0.0F;  // measured: 0.3 and 0.6 raised swaps 1 -> 9 (nominal)
  // Lost-leg recovery: when the silhouette left uncovered below the hips
  // exceeds factor x its running mean + margin, each leg gets a wide search.
  float lost_leg_factor = 1.6F;
  float lost_leg_margin_px = 40.0F;
  int recovery_particles = 24;
  int recovery_iterations = 12;

  // One-off budget of model generation and of re-acquisition after a loss.
  int acquisition_particles = 32;
  int acquisition_iterations = 20;
  // Model generation screens each candidate model (facing x scale) with this
  // smaller budget, then acquires the best one with the full budget above.
  int screening_particles = 16;
  int screening_iterations = 10;

  // Validity: a registered frame whose mismatch (fraction of the silhouette
  // area) exceeds the running typical value by `mismatch_rise`, or exceeds
  // `max_mismatch_fraction`, is not trusted; neither is a silhouette whose
  // area is outside [min, max] x the first one's. (Unmodelled arms keep the
  // typical mismatch near 0.2 on real silhouettes.)
  float max_mismatch_fraction = 0.55F;
  float mismatch_rise = 0.2F;
  float min_area_ratio = 0.55F;
  float max_area_ratio = 1.6F;
  // While lost, try to re-acquire every this many frames (acquisition is
  // ~50x a tracking frame).
  int reacquire_interval_frames = 6;
};

}  // namespace stridecam
