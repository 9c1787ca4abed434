// Everything the tracker can be told. Budgets are per stage: a frame runs
// one trunk stage, `leg_passes` x 2 leg stages and 2 foot stages, each
// particles x (iterations + 1) cost evaluations: 8 x 5 + 2 x 9 x 7 + 2 x 6 x 5
// = 226 by default (a foot evaluation draws only the foot: ~1/3 of a leg's).
#pragma once

#include <array>
#include <cstdint>

#include "algo/body/body_model.hpp"
#include "algo/body/range_of_motion.hpp"

namespace stridecam {

// One stage's search window in an acquisition, relative to the model.
struct AcquisitionWindow {
  float translation_per_stature = 0;  // px per px of the model's stature
  float trunk_deg = 0;
  float pelvis_deg = 0;
  std::array<float, 3> leg_deg{};  // thigh, shank, foot
};

struct TrackerConfig {
  int width_px = 320;  // processing resolution of the silhouettes
  int height_px = 180;
  float fps = 120.0F;
  FacingChoice facing = FacingChoice::kAuto;
  // Stature for the generated model: both known gives it in pixels; else the
  // height of the silhouette it is generated from does.
  float subject_height_m = 0.0F;
  float pixels_per_metre = 0.0F;  // at the processing resolution

  // Per-frame budget (the default fits the 120 fps instruction budget).
  int particles = 9;  // keeps the frame, foot stage included, within 6 M instructions
  int iterations = 6;
  // The trunk stage draws the whole body per evaluation (~2x a leg
  // evaluation) and moves least between frames: a smaller swarm.
  int trunk_particles = 8;
  int trunk_iterations = 4;
  int leg_passes = 1;  // 2 was no better, at 1.7x the cost (docs/experiments.md)
  // The foot stage, after the leg stages: the shoe's rotation and its joint's
  // slack against the shank's ankle (each axis within +-ankle_slack_fraction
  // of the stature, moving at most ankle_slack_window_fraction per frame at
  // 120 fps; 3 px and 0.5 px at 110 px). A rigid ankle of published
  // proportions tilted the stance foot toe-up (docs/design/tracking.md).
  int foot_particles = 6;
  int foot_iterations = 4;
  // The budgets above are those of a 120 fps camera. A slower one leaves more
  // time per frame, so each stage's particles and iterations + 1 grow by
  // sqrt(120 / fps) (at most 2x the evaluations, at 60 fps): the tracker's
  // share of the core stays that of 120 fps (docs/design/tracking.md).
  bool budget_per_frame_period = true;
  float ankle_slack_fraction = 0.027F;
  float ankle_slack_window_fraction = 0.0045F;
  std::uint64_t seed = 1;

  // Temporal prior: cost pixels for a deviation of one window half-width
  // (on top of the window around the prediction). Without it the legs swap
  // more often; a heavier pull did no better.
  float prior_px = 1.0F;
  // Search half-widths per frame at 120 fps (scaled by 120 / fps), widened by
  // `velocity_window_gain` x the predicted per-frame change.
  float translation_window_px = 2.5F;
  float trunk_window_deg = 2.5F;
  // The pelvis relative to the trunk. A silhouette shows no pelvic landmark:
  // searched, the pelvis angle is noise; 0 holds it at the tilt the
  // acquisition found.
  float pelvis_window_deg = 0.0F;
  float thigh_window_deg = 5.0F;
  float shank_window_deg = 7.0F;
  float foot_window_deg = 9.0F;
  float velocity_window_gain = 0.5F;
  float velocity_damping = 0.85F;  // constant-velocity prediction, damped
  // The paper's continuity rule (section 2.5) applied after registration:
  // exchange the legs when that fits the predicted angles clearly better.
  bool continuity_swap_check = true;
  // Which chain is the near leg (LegIdentityResolver): its evidence is
  // remembered this long, except where the legs come together (the only
  // place the chains can exchange). At 0.97 a frame (0.14 s at 240 fps) a
  // wrong burst once a stride turned the labels over for a quarter stride.
  // Dev set, edges alone: swap episodes 76 (0.97/frame), 44 (1 s), 34 (2 s);
  // with shading 3, frames with the identity wrong (mean over clips): 0.25 s
  // 3.8 %, 0.5 s 4.7 %, 1 s 5.4 %; with the legs-together hold as well: 1 s
  // 3.6 %, 2 s 4.1 % (docs/experiments.md).
  float leg_identity_memory_s = 1.0F;
  // The weight of the shading cue (the near leg is the brighter: the far one
  // is further from the light and in its shadow) beside the occlusion
  // edges'; 0: edges alone. Dev: 1 -> 8.5 %, 3 -> 5.4 % (memory 1 s).
  float leg_identity_shading_weight = 3.0F;
  // The trunk's rotation bound from the reference pose (it has no proximal
  // segment); every other segment is bounded relative to its proximal one.
  float rotation_limit_deg = 120.0F;
  // Anatomical joint ranges: no stage searches outside them, and a frame
  // whose output joints fall outside is invalid (Tracker::out_of_range_frames).
  RangeOfMotion range_of_motion;

  // The floor: the lowest silhouette row of recent frames (it follows a
  // lower one at once and lets go of it at `floor_release_px_per_s`). Each
  // model pixel below it costs `floor_weight` on top of its mismatch, so a
  // stance foot whose shoe the segmentation lost stays on the belt instead
  // of tipping into it.
  int floor_weight = 2;
  float floor_release_px_per_s = 2.0F;

  // Cost per pixel where the two legs overlap (see PoseSearch).
  float leg_overlap_weight = 0.0F;  // off: a weight raised left/right swaps
  // Lost-leg recovery: when the silhouette left uncovered below the hips
  // exceeds factor x its running mean + margin, each leg gets a wide search.
  float lost_leg_factor = 1.6F;
  float lost_leg_margin_px = 40.0F;
  int recovery_particles = 24;
  int recovery_iterations = 12;
  // A leg can settle into a wrong fit the per-frame window cannot leave (a
  // shank folded up into loose shorts, a far leg lying on the near one) with
  // no jump in uncovered pixels to call it lost. So every
  // `range_search_interval_frames` (at 120 fps; 0: never) one leg, the two
  // in turn, is searched over its whole range of motion, and the result is
  // kept only if it lowers the mismatch by more than `range_search_min_gain`
  // of the silhouette's area. Dev set, tracker seeds 1-3, mean over seeds of
  // the mean over clips of the worst limb r: none 0.689, every 10 frames
  // 0.719, every 5 0.746, every 3 0.740; frames with the identity wrong 5.6,
  // 4.9, 3.9, 4.9 % (docs/experiments.md). Every 5: ~29 evaluations a frame.
  int range_search_interval_frames = 5;
  float range_search_min_gain = 0.03F;
  int range_search_particles = 16;
  int range_search_iterations = 8;

  // One-off budget of model generation and of re-acquisition after a loss.
  int acquisition_particles = 32;
  int acquisition_iterations = 20;
  // Model generation screens each candidate model (facing x scale) with this
  // smaller budget, then searches the best one again with the full budget
  // above (medium and fine stages, from its screened pose).
  int screening_particles = 16;
  int screening_iterations = 10;

  // The runner's scale, fitted over many frames: model generation picks it
  // from one silhouette, which an arm or a stride can make look a few percent
  // taller or shorter. After generation, every `calibration_interval_frames`
  // (at 120 fps) a tracked silhouette and its pose are kept; once
  // `calibration_frames` are kept (about one stride) the stature is fitted
  // to all of them at once, each candidate re-posing every kept frame with a
  // small search (`calibration_particles` x (`calibration_iterations` + 1)
  // per stage). 0 frames: off.
  int calibration_frames = 8;
  int calibration_interval_frames = 10;
  int calibration_particles = 8;
  int calibration_iterations = 4;

  // Validity: a registered frame whose mismatch (fraction of the silhouette
  // area) exceeds the running typical value by `mismatch_rise`, or exceeds
  // `max_mismatch_fraction`, is not trusted; neither is a silhouette whose
  // area is outside [min, max] x the first one's. (Unmodelled arms keep the
  // typical mismatch near 0.2 on real silhouettes.)
  float max_mismatch_fraction = 0.55F;
  float mismatch_rise = 0.2F;
  float min_area_ratio = 0.55F;
  float max_area_ratio = 1.6F;
  // A registered frame whose fit quality (PoseEstimate::fit) is below this
  // is output invalid, but tracking goes on from it. Chosen on the dev set:
  // 0.3 % of its frames, whose mean thigh/shank/foot error is 69 deg against
  // 10 deg for the rest (docs/design/tracking.md, "Fit quality").
  float min_fit = 0.45F;
  // A model is generated only from a silhouette shaped like a runner: at
  // least this fraction of the frame's height, and taller than
  // `min_generation_aspect` x its width. A speck of encoder noise in the
  // empty lead-in, taken for the runner, made a 17 px model that fitted no
  // later frame (and whose area made every real silhouette "implausible").
  float min_generation_height_fraction = 0.2F;
  float min_generation_aspect = 0.8F;
  // The model is generated from a silhouette typical in area of the first
  // this many seconds after one appears, not from the first: a runner half
  // found on the first frame (legs lost against shorts of the wall's grey)
  // made a model of the trunk alone. 0: from the first.
  float generation_window_s = 0.25F;
  // A generated model lost this long (seconds) is dropped and generated again.
  float regenerate_after_s = 0.5F;
  // A generated model is dropped too when most silhouettes (a running share
  // with a time constant of half this, seconds) are outside the area range
  // of the one it was made from: tune11-14's first model, made from the
  // trunk alone, was re-acquired on the few frames that lost the legs and so
  // never stayed lost long enough (analyze: 574 -> 789 frames tracked, 5 -> 7
  // strides; the other 29 slot-14 draws and dev unchanged). 0: off.
  float resize_after_s = 0.5F;
  // While lost, try to re-acquire every this many frames (acquisition is
  // ~50x a tracking frame).
  int reacquire_interval_frames = 6;

  // Acquisition: a wide stage (the legs over their range of motion), then
  // medium and fine stages around its pose.
  AcquisitionWindow wide_window = {0.12F, 30.0F, 15.0F, {150.0F, 160.0F, 100.0F}};
  AcquisitionWindow medium_window = {0.03F, 8.0F, 8.0F, {30.0F, 35.0F, 40.0F}};
  AcquisitionWindow fine_window = {0.015F, 4.0F, 4.0F, {8.0F, 10.0F, 12.0F}};
  // Model generation's candidate statures, relative to the subject's known
  // one or to the one guessed from the silhouette (its runners come out at
  // 0.94 or 0.98; 1.06 was never chosen in 50 runs), the first screened first.
  std::array<float, 3> known_stature_scales = {1.0F, 0.97F, 1.03F};
  std::array<float, 4> guessed_stature_scales = {0.98F, 0.90F, 0.94F, 1.02F};
};

}  // namespace stridecam
