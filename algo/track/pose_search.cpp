#include "algo/track/pose_search.hpp"

#include "algo/core/math_constants.hpp"
#include "algo/track/contract_angles.hpp"

namespace stridecam {
namespace {

// The interval of v for which sign * v lies in [lo, hi].
void signed_interval(float sign, float lo, float hi, float* v_lo, float* v_hi) {
  if (sign > 0) {
    *v_lo = lo;
    *v_hi = hi;
  } else {
    *v_lo = -hi;
    *v_hi = -lo;
  }
}

// [centre - w, centre + w] intersected with [lo, hi]; a window entirely
// outside the limits becomes the strip of width w along the nearer limit.
void intersect(float centre, float w, float lo, float hi, float* out_lo, float* out_hi) {
  float a = centre - w > lo ? centre - w : lo;
  float b = centre + w < hi ? centre + w : hi;
  if (a > b) {
    if (centre + w < lo) {
      a = lo;
      b = lo + w < hi ? lo + w : hi;
    } else {
      b = hi;
      a = hi - w > lo ? hi - w : lo;
    }
  }
  *out_lo = a;
  *out_hi = b;
}

// The search keeps this far inside every joint's range, so the angles measured
// from the posed landmarks (float atan2) never read just outside it.
constexpr float kRangeMarginDeg = 0.05F;

float clamp_to(float x, float lo, float hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

float prior_term(float x, float centre, float half_width) {
  if (half_width <= 0) return 0;
  const float u = (x - centre) / half_width;
  return u * u;
}

}  // namespace

float PoseSearch::search_trunk(const BodyPose& centre, const SearchWindow& window,
                               StageBudget budget, BodyPose* pose) {
  const int trunk = index_of(BodySegment::kTrunk);
  const int pelvis = index_of(BodySegment::kPelvis);
  project_into_range(pose);
  // The pelvis is searched relative to the trunk: a silhouette shows almost
  // none of it (trunk and thighs cover it), so alone it would wander to
  // cover an arm; tied to the trunk it only follows the small pelvic tilt.
  auto to_vars = [&](const BodyPose& p, float* v) {
    v[0] = p.tx_px;
    v[1] = p.ty_px;
    v[2] = p.rotation_rad[trunk];
    v[3] = p.rotation_rad[pelvis] - p.rotation_rad[trunk];
  };
  float c[4];
  float start[4];
  to_vars(centre, c);
  to_vars(*pose, start);
  const float w[4] = {window.translation_px, window.translation_px, window.trunk_rad,
                      window.pelvis_rad};
  SwarmProblem problem;
  problem.dims = 4;
  for (int d = 0; d < 4; ++d) {
    problem.lower[d] = c[d] - w[d];
    problem.upper[d] = c[d] + w[d];
  }
  intersect(c[3], w[3], -pelvis_tilt_limit_rad_, pelvis_tilt_limit_rad_, &problem.lower[3],
            &problem.upper[3]);
  // The trunk's rotation keeps both hips (thigh + trunk) in range for every
  // tilt of the box; if no rotation does, the tilt stays where it starts
  // (a pose inside the bounds, so its own trunk rotation qualifies).
  float trunk_lo = 0;
  float trunk_hi = 0;
  if (!trunk_limits(*pose, problem.lower[3], problem.upper[3], &trunk_lo, &trunk_hi)) {
    problem.lower[3] = problem.upper[3] = start[3];
    trunk_limits(*pose, start[3], start[3], &trunk_lo, &trunk_hi);
  }
  intersect(c[2], w[2], trunk_lo, trunk_hi, &problem.lower[2], &problem.upper[2]);
  problem.seed_count = 2;
  for (int d = 0; d < 4; ++d) {
    problem.seeds[0][d] = c[d];
    problem.seeds[1][d] = start[d];
  }
  BodyPose trial = *pose;
  auto apply = [&](const float* x, BodyPose* p) {
    p->tx_px = x[0];
    p->ty_px = x[1];
    p->rotation_rad[trunk] = x[2];
    p->rotation_rad[pelvis] = x[2] + x[3];
  };
  auto cost = [&](const float* x) {
    apply(x, &trial);
    ++evaluations_;
    float prior = 0;
    for (int d = 0; d < 4; ++d)
      prior += prior_term(x[d], c[d], w[d]);
    return static_cast<float>(cost_.full_mismatch(trial)) + prior_px_ * prior;
  };
  const SwarmResult r = swarm_.minimize(problem, budget.particles, budget.iterations, rng_, cost);
  apply(r.best.data(), pose);
  return r.best_cost;
}

void PoseSearch::set_model_geometry(const BodyModel& model, const RangeOfMotion& range) {
  const BodyPose identity;
  const SegmentTransforms t = segment_transforms(model, trunk_centroid(model), identity);
  const SegmentAngles ref = contract_segment_angles(posed_landmarks(model, t), model.facing, true);
  const JointAngles ref_joints = joint_angles_from(ref);
  // Facing right a contract angle is (reference - rotation); facing left
  // (reference + rotation): image y points down, and forward is -x facing left.
  const float s = model.facing == Facing::kRight ? 1.0F : -1.0F;
  facing_sign_ = s;
  const float m = kRangeMarginDeg;
  hip_min_deg_ = range.hip_min_deg + m;
  hip_max_deg_ = range.hip_max_deg - m;
  for (int chain = 0; chain < 2; ++chain) {
    ref_thigh_deg_[chain] = ref.thigh_deg[chain];
    const float ref_knee = ref_joints.knee_deg[chain];
    const float ref_ankle = ref_joints.ankle_deg[chain];
    // knee = ref + s * (shank - thigh rotation)
    signed_interval(s, (range.knee_min_deg + m - ref_knee) * kRadPerDeg,
                    (range.knee_max_deg - m - ref_knee) * kRadPerDeg, &leg_lower_[chain][1],
                    &leg_upper_[chain][1]);
    // ankle = ref - s * (foot - shank rotation)
    signed_interval(s, (ref_ankle - range.ankle_max_deg + m) * kRadPerDeg,
                    (ref_ankle - range.ankle_min_deg - m) * kRadPerDeg, &leg_lower_[chain][2],
                    &leg_upper_[chain][2]);
  }
}

float PoseSearch::trunk_deg(const BodyPose& pose) const {
  const SegmentTransforms t = segment_transforms(cost_.model(), cost_.trunk_pivot(), pose);
  return contract_segment_angles(posed_landmarks(cost_.model(), t), cost_.model().facing, true)
      .trunk_deg;
}

// hip = thigh + trunk in [hip_min, hip_max], thigh = ref - s * rotation.
void PoseSearch::thigh_limits(int chain, float trunk, float* lo, float* hi) const {
  const float ref = ref_thigh_deg_[chain];
  signed_interval(facing_sign_, (ref - (hip_max_deg_ - trunk)) * kRadPerDeg,
                  (ref - (hip_min_deg_ - trunk)) * kRadPerDeg, lo, hi);
}

// The trunk stage turns the trunk and pelvis rigidly: at rotation r and tilt
// t the contract trunk angle is g(t) + s * r (an upward axis: + leans it
// forward facing right), g(t) that of rotation 0. The thighs' angles do not
// move (rotations are absolute), so each hip bounds s * r from both sides; g
// is monotonic over the tilt's small range, so its extremes are at the ends.
bool PoseSearch::trunk_limits(const BodyPose& pose, float tilt_lo, float tilt_hi, float* lo,
                              float* hi) const {
  const int trunk = index_of(BodySegment::kTrunk);
  const int pelvis = index_of(BodySegment::kPelvis);
  BodyPose upright = pose;
  upright.rotation_rad[trunk] = 0;
  upright.rotation_rad[pelvis] = tilt_lo;
  const float g_a = trunk_deg(upright);
  upright.rotation_rad[pelvis] = tilt_hi;
  const float g_b = trunk_deg(upright);
  const float g_min = g_a < g_b ? g_a : g_b;
  const float g_max = g_a < g_b ? g_b : g_a;
  float u_lo = -1e9F;  // bounds of s * r, degrees
  float u_hi = 1e9F;
  for (int chain = 0; chain < 2; ++chain) {
    const float thigh =
        ref_thigh_deg_[chain] -
        facing_sign_ * pose.rotation_rad[index_of(kLegChain[chain][0])] * kDegPerRad;
    // hip_min <= thigh + g + u <= hip_max for every g in [g_min, g_max]
    const float need_lo = hip_min_deg_ - thigh - g_min;
    const float need_hi = hip_max_deg_ - thigh - g_max;
    u_lo = need_lo > u_lo ? need_lo : u_lo;
    u_hi = need_hi < u_hi ? need_hi : u_hi;
  }
  signed_interval(facing_sign_, u_lo * kRadPerDeg, u_hi * kRadPerDeg, lo, hi);
  *lo = *lo > -rotation_limit_rad_ ? *lo : -rotation_limit_rad_;
  *hi = *hi < rotation_limit_rad_ ? *hi : rotation_limit_rad_;
  return *lo <= *hi;
}

// Only what is outside moves: a pose inside the bounds is returned bit for bit.
void PoseSearch::project_into_range(BodyPose* pose) const {
  const int trunk = index_of(BodySegment::kTrunk);
  const int pelvis = index_of(BodySegment::kPelvis);
  float* r = pose->rotation_rad.data();
  const float tilt = r[pelvis] - r[trunk];
  const float tilt_in = clamp_to(tilt, -pelvis_tilt_limit_rad_, pelvis_tilt_limit_rad_);
  const float trunk_in = clamp_rotation(r[trunk]);
  if (trunk_in != r[trunk] || tilt_in != tilt) {
    r[trunk] = trunk_in;
    r[pelvis] = trunk_in + tilt_in;
  }
  const float trunk_now = trunk_deg(*pose);
  for (int chain = 0; chain < 2; ++chain) {
    const int thigh = index_of(kLegChain[chain][0]);
    const int shank = index_of(kLegChain[chain][1]);
    const int foot = index_of(kLegChain[chain][2]);
    float lo = 0;
    float hi = 0;
    thigh_limits(chain, trunk_now, &lo, &hi);
    const float knee = r[shank] - r[thigh];
    const float ankle = r[foot] - r[shank];
    const float thigh_in = clamp_to(r[thigh], lo, hi);
    const float knee_in = clamp_to(knee, leg_lower_[chain][1], leg_upper_[chain][1]);
    const float ankle_in = clamp_to(ankle, leg_lower_[chain][2], leg_upper_[chain][2]);
    const bool shank_moves = thigh_in != r[thigh] || knee_in != knee;
    if (shank_moves) {
      r[thigh] = thigh_in;
      r[shank] = thigh_in + knee_in;
    }
    if (shank_moves || ankle_in != ankle) r[foot] = r[shank] + ankle_in;
  }
}

float PoseSearch::search_leg(int chain, const BodyPose& centre, const SearchWindow& window,
                             StageBudget budget, BodyPose* pose) {
  int seg[3];
  for (int k = 0; k < 3; ++k)
    seg[k] = index_of(kLegChain[chain][k]);
  project_into_range(pose);
  cost_.begin_leg_stage(*pose, chain);
  // Search variables: thigh rotation, shank relative to thigh, foot relative
  // to shank — the joint angles the range of motion bounds.
  auto to_vars = [&](const BodyPose& p, float* v) {
    v[0] = p.rotation_rad[seg[0]];
    v[1] = p.rotation_rad[seg[1]] - p.rotation_rad[seg[0]];
    v[2] = p.rotation_rad[seg[2]] - p.rotation_rad[seg[1]];
  };
  float c[3];
  float start[3];
  to_vars(centre, c);
  to_vars(*pose, start);
  SwarmProblem problem;
  problem.dims = 3;
  // The hip is bounded from the trunk, which this stage does not move.
  float lo[3] = {0, leg_lower_[chain][1], leg_lower_[chain][2]};
  float hi[3] = {0, leg_upper_[chain][1], leg_upper_[chain][2]};
  thigh_limits(chain, trunk_deg(*pose), &lo[0], &hi[0]);
  for (int k = 0; k < 3; ++k) {
    intersect(c[k], window.leg_rad[k], lo[k], hi[k], &problem.lower[k], &problem.upper[k]);
    problem.seeds[0][k] = c[k];
    problem.seeds[1][k] = start[k];
  }
  problem.seed_count = 2;
  BodyPose trial = *pose;
  auto apply = [&](const float* x, BodyPose* p) {
    p->rotation_rad[seg[0]] = x[0];
    p->rotation_rad[seg[1]] = x[0] + x[1];
    p->rotation_rad[seg[2]] = x[0] + x[1] + x[2];
  };
  auto cost = [&](const float* x) {
    apply(x, &trial);
    float prior = 0;
    for (int k = 0; k < 3; ++k)
      prior += prior_term(x[k], c[k], window.leg_rad[k]);
    ++evaluations_;
    const float mismatch = static_cast<float>(cost_.leg_mismatch(trial));
    const float overlap =
        overlap_weight_ > 0 ? overlap_weight_ * static_cast<float>(cost_.leg_overlap()) : 0.0F;
    return mismatch + overlap + prior_px_ * prior;
  };
  const SwarmResult r = swarm_.minimize(problem, budget.particles, budget.iterations, rng_, cost);
  apply(r.best.data(), pose);
  return r.best_cost;
}

// The foot's rotation relative to the shank and its joint's slack: where the
// shoe sits against the shank's ankle. A model of published proportions puts
// the ankle a few pixels off the runner's (on the nominal clip the tracked
// ankle sat 2.6 px low in stance); a rigid joint then tilts the shoe to fit
// (toe up by ~8 degrees in early stance). Only the foot is drawn per
// evaluation, so this stage costs about a third of a leg stage.
float PoseSearch::search_foot(int chain, const BodyPose& centre, const SearchWindow& window,
                              StageBudget budget, BodyPose* pose) {
  const int shank = index_of(kLegChain[chain][1]);
  const int foot = index_of(kLegChain[chain][2]);
  project_into_range(pose);
  cost_.begin_leg_stage(*pose, chain, 2);
  auto to_vars = [&](const BodyPose& p, float* v) {
    v[0] = p.rotation_rad[foot] - p.rotation_rad[shank];
    v[1] = p.ankle_slack_px[chain].x;
    v[2] = p.ankle_slack_px[chain].y;
  };
  float c[3];
  float start[3];
  to_vars(centre, c);
  to_vars(*pose, start);
  const float w[3] = {window.leg_rad[2], window.ankle_slack_px, window.ankle_slack_px};
  SwarmProblem problem;
  problem.dims = 3;
  intersect(c[0], w[0], leg_lower_[chain][2], leg_upper_[chain][2], &problem.lower[0],
            &problem.upper[0]);
  for (int k = 1; k < 3; ++k) {
    intersect(c[k], w[k], -ankle_slack_limit_px_, ankle_slack_limit_px_, &problem.lower[k],
              &problem.upper[k]);
  }
  problem.seed_count = 2;
  for (int k = 0; k < 3; ++k) {
    problem.seeds[0][k] = start[k];
    problem.seeds[1][k] = c[k];
  }
  BodyPose trial = *pose;
  auto apply = [&](const float* x, BodyPose* p) {
    p->rotation_rad[foot] = p->rotation_rad[shank] + x[0];
    p->ankle_slack_px[chain] = {x[1], x[2]};
  };
  auto cost = [&](const float* x) {
    apply(x, &trial);
    float prior = 0;
    for (int k = 0; k < 3; ++k)
      prior += prior_term(x[k], c[k], w[k]);
    ++evaluations_;
    return static_cast<float>(cost_.leg_mismatch(trial)) + prior_px_ * prior;
  };
  const SwarmResult r = swarm_.minimize(problem, budget.particles, budget.iterations, rng_, cost);
  apply(r.best.data(), pose);
  return r.best_cost;
}

}  // namespace stridecam
