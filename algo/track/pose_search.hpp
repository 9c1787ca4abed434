// The staged registration search: the trunk stage (tx, ty, trunk and pelvis
// rotation, whole body drawn) and one stage per leg (thigh, shank, foot, the
// rest of the body fixed), each a particle swarm over a box around a centre
// pose with a quadratic pull towards that centre (the temporal prior).
// Searching the chain stage by stage spends the budget on 3-4 dimensions at a
// time instead of 10. A foot stage per leg then places the shoe.
#pragma once

#include <array>
#include <cstdint>

#include "algo/body/range_of_motion.hpp"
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
  // contract's joint angles; call after every PoseCost::set_model(). Every
  // stage then searches only poses whose hips, knees and ankles are inside
  // `range` (hips from the trunk line, as the contract measures them).
  void set_model_geometry(const BodyModel& model, const RangeOfMotion& range);
  // The nearest pose inside the bounds, joint by joint from the trunk down
  // (each stage starts from its pose projected so).
  void project_into_range(BodyPose* pose) const;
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
  // The contract's trunk angle of `pose` (it moves with the pelvis's tilt too).
  float trunk_deg(const BodyPose& pose) const;
  // The thigh rotations that keep the hip in range under a trunk at `trunk_deg`.
  void thigh_limits(int chain, float trunk_deg, float* lo, float* hi) const;
  // The trunk rotations that keep both hips of `pose` in range for every
  // pelvic tilt in [tilt_lo, tilt_hi]; false if there is none.
  bool trunk_limits(const BodyPose& pose, float tilt_lo, float tilt_hi, float* lo, float* hi) const;

  PoseCost& cost_;
  SwarmOptimizer swarm_;
  Xorshift64 rng_;
  float rotation_limit_rad_ = 2.1F;
  float pelvis_tilt_limit_rad_ = 0.26F;  // pelvis vs trunk, +-15 degrees
  // Per chain: limits of (unused, shank - thigh, foot - shank), radians; the
  // thigh's depend on the trunk (thigh_limits).
  float leg_lower_[2][3] = {};
  float leg_upper_[2][3] = {};
  // Contract thigh angle = ref_thigh_deg_ - facing_sign_ * rotation (degrees).
  float ref_thigh_deg_[2] = {};
  float facing_sign_ = 1;
  float hip_min_deg_ = 0, hip_max_deg_ = 0;
  float prior_px_ = 0;
  float overlap_weight_ = 0;
  float ankle_slack_limit_px_ = 0;
  int evaluations_ = 0;
};

}  // namespace stridecam
