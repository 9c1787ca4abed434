// Scores a tracked clip against the generator's truth.
#pragma once

#include <string>
#include <vector>

#include "algo/track/tracker.hpp"
#include "tests/bench/tracking_bench_bounds.hpp"
#include "tests/bench/tracking_bench_io.hpp"

namespace stridecam::bench::tracking {

inline constexpr int kColumns = 14;  // angles.csv order, trunk .. l_ankle
inline constexpr const char* kColumnNames[kColumns] = {
    "trunk",  "pelvis", "r_thigh", "l_thigh", "r_shank", "l_shank", "r_foot",
    "l_foot", "r_hip",  "l_hip",   "r_knee",  "l_knee",  "r_ankle", "l_ankle"};

struct ScoreInput {
  bool facing_right_truth = true;
  double fps = 120;  // for the smoothing `analyze` applies
  std::vector<AngleRow> truth;
  std::vector<AngleRow> estimate;
  std::vector<float> fit;  // per frame, the estimate's fit quality (0 when invalid)
  // Offline, the legs are labelled over the whole clip (label_near_chains),
  // as `stridecam analyze` labels them before writing angles.csv.
  std::vector<LegLabelFrame> leg_frames;  // with the tracker's own label of each
  void add(const AngleRow& t, const PoseEstimate& e);
  // The estimate's legs relabelled as the whole clip decides (scoring does it).
  Status label_legs_over_the_clip();
  // Then the far leg repaired from the near one half a stride away, as
  // `stridecam analyze` does (far_leg_repair.hpp); joints follow the segments.
  bool near_right = true;  // the tracker's facing: right shows the right leg
  Status repair_far_leg_over_the_clip();
};

struct ColumnScore {
  double r = 0;
  double rmse_deg = 0;
  double bias_deg = 0;
  double rmse_unbiased_deg = 0;  // after removing the constant bias
  // The same frames after the smoothing spline `analyze` writes angles.csv
  // with (the paper, too, validated its smoothed angles).
  double rmse_smoothed_deg = 0;
};

struct ScenarioScore {
  std::string name;
  ColumnScore column[kColumns];
  int compared_frames = 0;
  int swap_episodes = 0;
  int swapped_frames = 0;
  double identity_error_pct = 0;  // swapped frames, % of the compared ones
  // Spearman's rho of the compared frames' fit against their angle error:
  // the mean |error| of both thighs, shanks and feet, the legs labelled as
  // they fit the truth best (a swap is an identity error, which no
  // silhouette fit can see). Clearly negative when fit means something.
  double fit_spearman = 0;
  std::vector<float> fit_values, frame_errors_deg;  // the compared frames', for a set's rho
  double valid_pct = 0;
  double segmentation_ns = 0;
  double registration_ns = 0;
  bool facing_detected_right = true;
  bool facing_truth_right = true;
  double model_stature_px = 0;  // the generated model's (after calibration)
  RangeOfMotionTally range_of_motion;
  // A lens clip is scored as `analyze --calibration` reports it (the tracked
  // joints undistorted); these are the figures of the recorded image.
  bool through_calibration = false;
  double uncalibrated_r_min = 0;           // thighs, shanks, feet
  double uncalibrated_joint_rmse_max = 0;  // hips, knees, ankles
};

void score_scenario(const ScoreInput& input, ScenarioScore* score);
void print_scenario(const ScenarioScore& score, const char* input_name);
// The lowest thigh/shank/foot r and the largest hip/knee/ankle RMSE.
double lowest_limb_r(const ScenarioScore& score);
double largest_joint_rmse_deg(const ScenarioScore& score);
// The worst identity error and the fit's rho over all the clips' frames
// pooled (and the least negative clip's), the line before the final one.
void print_fit_line(const std::vector<ScenarioScore>& scores);
void print_final_line(const std::vector<ScenarioScore>& scores, long instr_per_frame);

}  // namespace stridecam::bench::tracking
