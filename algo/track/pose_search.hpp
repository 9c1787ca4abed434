// The staged registration search: the trunk stage (tx, ty, trunk and pelvis
// rotation, whole body drawn) and one stage per leg (thigh, shank, foot, the
// rest of the body fixed), each a particle swarm over a box around a centre
// pose with a quadratic pull towards that centre (the temporal prior).
// Searching the chain stage by stage spends the budget on 3-4 dimensions at a
// time instead of 10. A foot stage per leg then places the shoe.
#pragma once

#include <array>
#include <cstdint>

#include "algo/track/body_pose.hpp"
#include "algo/track/pose_cost.hpp"
#include "algo/track/swarm_optimizer.hpp"

namespace stridecam {

// Half-widths of a search box around the centre pose.
struct SearchWindow {
  float translation_px = 0;
  float trunk_rad = 0;
  float pelvis_rad = 0;            // of the pelvis relative to the trunk
  std::array<float, 3> leg_rad{};  // thigh, shank, foot
  float ankle_slack_px = 0;        // of the foot's joint, each axis (search_foot)
};

// Anatomical range of motion in running (contract angles, degrees): the leg
// stages search the thigh and the knee and ankle angles inside these, so a
// knee never bends forwards and a foot never folds up onto the shin.
struct RangeOfMotion {
  float thigh_min_deg = -60, thigh_max_deg = 95;
  float knee_min_deg = -8, knee_max_deg = 150;
  float ankle_min_deg = -55, ankle_max_deg = 45;
};

struct StageBudget {
  int particles = 0;
  int iterations = 0;
};

class PoseSearch {
 public:
  explicit PoseSearch(PoseCost& cost) : cost_(cost) {}
  void reseed(std::uint64_t seed) { rng_.reseed(seed); }
  std::uint64_t rng_state() const { return rng_.state(); }

  // Absolute bounds of a rotation (the paper's +-90 degrees, widened for the
  // running range of motion).
  void set_rotation_limit(float limit_rad) { rotation_limit_rad_ = limit_rad; }
  // The model's reference-pose angles and facing turn rotations into the
  // contract's joint angles; call after every PoseCost::set_model().
  void set_model_geometry(const BodyModel& model, const RangeOfMotion& range);
  // Prior strength: pixels of cost for a deviation of one window half-width.
  void set_prior_px(float prior_px) { prior_px_ = prior_px; }
  // Cost per pixel a moving leg shares with the other leg: keeps one chain
  // from latching onto the other leg where they cross.
  void set_overlap_weight(float weight) { overlap_weight_ = weight; }
  // How far (each axis) the foot's joint may sit from the shank's ankle.
  void set_ankle_slack_limit(float px) { ankle_slack_limit_px_ = px; }

  // Each stage returns the best cost (mismatch pixels + prior) and updates
  // `pose` in place; `centre` is the prior's centre and the box's centre.
  float search_trunk(const BodyPose& centre, const SearchWindow& window, StageBudget budget,
                     BodyPose* pose);
  float search_leg(int chain, const BodyPose& centre, const SearchWindow& window,
                   StageBudget budget, BodyPose* pose);

  // The foot alone: its rotation and its joint's slack (BodyPose::ankle_slack_px),
  // the rest of the body fixed.
  float search_foot(int chain, const BodyPose& centre, const SearchWindow& window,
                    StageBudget budget, BodyPose* pose);

  int evaluations() const { return evaluations_; }
  void reset_evaluations() { evaluations_ = 0; }

 private:
  float clamp_rotation(float x) const {
    return x < -rotation_limit_rad_ ? -rotation_limit_rad_
                                    : (x > rotation_limit_rad_ ? rotation_limit_rad_ : x);
  }

  PoseCost& cost_;
  SwarmOptimizer swarm_;
  Xorshift64 rng_;
  float rotation_limit_rad_ = 2.1F;
  float pelvis_tilt_limit_rad_ = 0.26F;  // pelvis vs trunk, +-15 degrees
  // Per chain: limits of (thigh rotation, shank - thigh, foot - shank), radians.
  float leg_lower_[2][3] = {};
  float leg_upper_[2][3] = {};
  float prior_px_ = 0;
  float overlap_weight_ = 0;
  float ankle_slack_limit_px_ = 0;
  int evaluations_ = 0;
};

}  // namespace stridecam
