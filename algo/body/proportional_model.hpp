// A body model built from published segment proportions, so no frame needs
// hand labelling. Heights of the joints above the floor follow Winter
// (Biomechanics and Motor Control of Human Movement, 4th ed., fig. 4.1: hip
// 0.530 H, knee 0.285 H, ankle 0.039 H, foot length 0.152 H, chin 0.870 H,
// shoulder 0.818 H); sagittal depths of the segments follow the same figure
// and de Leva (1996) segment radii, rounded for a lean runner in tights.
// The runner is shod: the sole line (heel -> toe of the shoe, the contract's
// foot axis) lies kShoeStack below Winter's barefoot floor, so the ankle
// centre is 0.060 H above it (a running shoe's ~35 mm heel stack; RBDS001's
// static trial puts the heel-toe marker line 0.065 H below the ankle), with a
// shoe 0.158 H long reaching 0.048 H behind the ankle. Without the shoe the
// fitted foot tilted ~10 degrees to reach the sole.
// The reference pose is upright: every segment vertical, soles flat.
#pragma once

#include "algo/body/body_model.hpp"

namespace stridecam {

inline constexpr float kShoeStack = 0.021F;  // fraction of stature
// Neck (chin height) above the sole of the shoe.
inline constexpr float kNeckAboveSole = 0.870F + kShoeStack;

struct ProportionalModelSpec {
  float stature_px = 0;  // standing body height in processing pixels
  Facing facing = Facing::kRight;
  Point2f floor_below_hip_px{};  // where the reference pose's soles stand
  int width_px = 0;              // processing resolution
  int height_px = 0;
  // Sagittal depth multipliers (1 = the table): the generator's width fit
  // adjusts them per runner.
  float trunk_depth_scale = 1.0F;
  float limb_depth_scale = 1.0F;
};

BodyModel proportional_body_model(const ProportionalModelSpec& spec);

// Stature of a model in pixels, from its own landmarks (neck kNeckAboveSole
// above the sole): exact for the proportional model, close for a labelled one.
float model_stature_px(const BodyModel& model);

// Standing height / height of a running silhouette's bounding box, for a first
// guess of the stature from one frame (measured on Fukuchi running trials:
// head top to lowest sole over a stride is 0.93 .. 0.99 of stature).
inline constexpr float kRunningHeightToStature = 1.0F / 0.96F;

}  // namespace stridecam
