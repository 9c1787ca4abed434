#include "tests/bench/tracking_bench_score.hpp"

#include "algo/gait/far_leg_repair.hpp"
#include "algo/gait/gait_defaults.hpp"
#include "algo/gait/series_smoother.hpp"
#include "algo/track/contract_angles.hpp"
#include "tests/bench/rank_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>

namespace stridecam::bench::tracking {

namespace {

// A row in angles.csv's column order: the segments, then the joints.
void fill_row(SegmentAngles a, const JointAngles& j, AngleRow& row) {
  for (int c = 0; c < kSegmentAngleChannels; ++c)
    row.value[c] = segment_angle(a, c);
  const float joints[] = {j.hip_deg[kRight], j.hip_deg[kLeft],    j.knee_deg[kRight],
                          j.knee_deg[kLeft], j.ankle_deg[kRight], j.ankle_deg[kLeft]};
  static_assert(kSegmentAngleChannels + std::size(joints) == kColumns);
  std::copy(std::begin(joints), std::end(joints), row.value + kSegmentAngleChannels);
}

}  // namespace

void ScoreInput::add(const AngleRow& t, const PoseEstimate& e) {
  truth.push_back(t);
  fit.push_back(e.valid ? e.fit : 0.0F);
  leg_frames.push_back(leg_label_frame_of(e));
  AngleRow row;
  row.valid = e.valid;
  if (e.valid) fill_row(e.angles, e.joints, row);
  estimate.push_back(row);
}

Status ScoreInput::label_legs_over_the_clip() {
  std::vector<std::uint8_t> swap(leg_frames.size());
  STRIDECAM_RETURN_IF_ERROR(sides_to_swap(leg_frames, LegLabellingConfig{}, swap));
  for (std::size_t f = 0; f < swap.size(); ++f) {
    if (!estimate[f].valid || swap[f] == 0) continue;
    for (int c = 2; c < kColumns; c += 2)  // each right column beside its left one
      std::swap(estimate[f].value[c], estimate[f].value[c + 1]);
    leg_frames[f].live_near_chain ^= 1;  // a second labelling finds nothing to swap
  }
  return Status::ok();
}

Status ScoreInput::repair_far_leg_over_the_clip() {
  std::vector<SegmentAngles> angles(estimate.size());
  std::vector<std::uint8_t> valid(estimate.size());
  for (std::size_t f = 0; f < estimate.size(); ++f) {
    valid[f] = estimate[f].valid ? 1 : 0;
    for (int c = 0; c < kSegmentAngleChannels; ++c)
      segment_angle(angles[f], c) = estimate[f].value[c];
  }
  auto repaired = repair_far_leg(angles, valid, near_right ? kRight : kLeft, fps);
  if (!repaired) return repaired.status();
  for (std::size_t f = 0; f < estimate.size(); ++f)
    if (valid[f]) fill_row(angles[f], joint_angles_from(angles[f]), estimate[f]);
  return Status::ok();
}

namespace {

// A frame is swapped when exchanging the estimate's legs fits the truth
// clearly better (thigh and shank); crossings, where both fit, do not count.
bool frame_swapped(const AngleRow& t, const AngleRow& e) {
  double keep = 0;
  double swap = 0;
  for (int c : {2, 4}) {
    const double er = e.value[c] - t.value[c];
    const double el = e.value[c + 1] - t.value[c + 1];
    const double sr = e.value[c] - t.value[c + 1];
    const double sl = e.value[c + 1] - t.value[c];
    keep += er * er + el * el;
    swap += sr * sr + sl * sl;
  }
  return keep > 200.0 && swap * 4.0 < keep;
}

// The mean |error| of thighs, shanks and feet (columns 2..7), with the
// estimate's legs exchanged if that fits the truth better.
float limb_error_deg(const AngleRow& t, const AngleRow& e) {
  double keep = 0;
  double swap = 0;
  for (int c = 2; c < 8; c += 2) {
    keep += std::fabs(std::remainder(e.value[c] - t.value[c], 360.0)) +
            std::fabs(std::remainder(e.value[c + 1] - t.value[c + 1], 360.0));
    swap += std::fabs(std::remainder(e.value[c] - t.value[c + 1], 360.0)) +
            std::fabs(std::remainder(e.value[c + 1] - t.value[c], 360.0));
  }
  return static_cast<float>(std::min(keep, swap) / 6.0);
}

// Each column's RMSE over the frames where truth and estimate are valid,
// after the estimate is smoothed as `analyze` smooths it.
void score_smoothed(const ScoreInput& in, std::size_t first, ScenarioScore* s) {
  const std::size_t n = in.estimate.size();
  std::vector<double> raw(n), smooth(n);
  std::vector<std::uint8_t> valid(n), smooth_valid(n);
  for (int c = 0; c < kColumns; ++c) {
    for (std::size_t f = 0; f < n; ++f) {
      valid[f] = in.estimate[f].valid ? 1 : 0;
      raw[f] = in.estimate[f].value[c];
    }
    unwrap_degrees(raw, valid);
    if (!smooth_series(raw, valid, {in.fps, kAngleSmoothingCutoffHz, kMaxFilledGapS}, smooth,
                       smooth_valid)
             .is_ok()) {
      continue;
    }
    double sum = 0;
    int count = 0;
    for (std::size_t f = first; f < n; ++f) {
      if (!in.truth[f].valid || !valid[f] || !smooth_valid[f]) continue;
      // Unwrapping may have moved the series by whole turns.
      const double d = std::remainder(smooth[f] - in.truth[f].value[c], 360.0);
      sum += d * d;
      ++count;
    }
    s->column[c].rmse_smoothed_deg = count > 0 ? std::sqrt(sum / count) : 0;
  }
}

}  // namespace

void score_scenario(const ScoreInput& tracked, ScenarioScore* s) {
  ScoreInput in = tracked;
  if (const Status labelled = in.label_legs_over_the_clip(); !labelled) {
    std::fprintf(stderr, "tracking bench: %.*s\n", static_cast<int>(labelled.message().size()),
                 labelled.message().data());
  }
  if (const Status repaired = in.repair_far_leg_over_the_clip(); !repaired) {
    std::fprintf(stderr, "tracking bench: %.*s\n", static_cast<int>(repaired.message().size()),
                 repaired.message().data());
  }
  s->facing_truth_right = in.facing_right_truth;
  // STRIDECAM_BENCH_DUMP=PREFIX writes truth and estimate side by side, and
  // the estimate's fit last, for plots, to PREFIX-<clip>.csv.
  if (const char* dump = std::getenv("STRIDECAM_BENCH_DUMP")) {
    const std::string path = std::string(dump) + "-" + s->name + ".csv";
    if (std::FILE* out = std::fopen(path.c_str(), "w")) {
      for (std::size_t f = 0; f < in.truth.size(); ++f) {
        std::fprintf(out, "%zu,%d,%d", f, in.truth[f].valid, in.estimate[f].valid);
        for (int c = 0; c < kColumns; ++c) {
          std::fprintf(out, ",%.2f,%.2f", in.truth[f].value[c], in.estimate[f].value[c]);
        }
        std::fprintf(out, ",%.3f\n", f < in.fit.size() ? in.fit[f] : 0.0F);
      }
      std::fclose(out);
    }
  }
  std::size_t first_valid = in.estimate.size();
  for (std::size_t f = 0; f < in.estimate.size(); ++f) {
    if (in.estimate[f].valid) {
      first_valid = f;
      break;
    }
  }
  int truth_valid = 0;
  int both_valid = 0;
  bool in_episode = false;
  double sum_t[kColumns] = {}, sum_e[kColumns] = {}, sum_tt[kColumns] = {}, sum_ee[kColumns] = {},
         sum_te[kColumns] = {}, sum_d[kColumns] = {}, sum_dd[kColumns] = {};
  for (std::size_t f = first_valid; f < in.estimate.size(); ++f) {
    const AngleRow& t = in.truth[f];
    const AngleRow& e = in.estimate[f];
    if (!t.valid) continue;
    ++truth_valid;
    if (!e.valid) continue;
    ++both_valid;
    const bool swapped = frame_swapped(t, e);
    if (swapped) ++s->swapped_frames;
    if (swapped && !in_episode) ++s->swap_episodes;
    in_episode = swapped;
    s->fit_values.push_back(in.fit[f]);
    s->frame_errors_deg.push_back(limb_error_deg(t, e));
    for (int c = 0; c < kColumns; ++c) {
      const double a = t.value[c];
      const double b = e.value[c];
      sum_t[c] += a;
      sum_e[c] += b;
      sum_tt[c] += a * a;
      sum_ee[c] += b * b;
      sum_te[c] += a * b;
      // Angles are wrapped to (-180, 180]: the error is the shorter way round.
      const double d = std::remainder(b - a, 360.0);
      sum_d[c] += d;
      sum_dd[c] += d * d;
    }
  }
  s->compared_frames = both_valid;
  s->valid_pct = truth_valid > 0 ? 100.0 * both_valid / truth_valid : 0;
  s->identity_error_pct = both_valid > 0 ? 100.0 * s->swapped_frames / both_valid : 0;
  s->fit_spearman = spearman_rho(s->fit_values, s->frame_errors_deg);
  if (both_valid < 2) return;
  score_smoothed(in, first_valid, s);
  const double n = both_valid;
  for (int c = 0; c < kColumns; ++c) {
    const double cov = sum_te[c] / n - (sum_t[c] / n) * (sum_e[c] / n);
    const double vt = sum_tt[c] / n - (sum_t[c] / n) * (sum_t[c] / n);
    const double ve = sum_ee[c] / n - (sum_e[c] / n) * (sum_e[c] / n);
    ColumnScore& k = s->column[c];
    k.r = vt > 0 && ve > 0 ? cov / std::sqrt(vt * ve) : 0;
    k.bias_deg = sum_d[c] / n;
    k.rmse_deg = std::sqrt(sum_dd[c] / n);
    k.rmse_unbiased_deg = std::sqrt(std::max(0.0, sum_dd[c] / n - k.bias_deg * k.bias_deg));
  }
}

void print_scenario(const ScenarioScore& s, const char* input_name) {
  std::printf(
      "scenario %s (%s): %d frames compared, valid %.1f%%, facing %s (truth %s), model stature "
      "%.1f px\n",
      s.name.c_str(), input_name, s.compared_frames, s.valid_pct,
      s.facing_detected_right ? "right" : "left", s.facing_truth_right ? "right" : "left",
      s.model_stature_px);
  std::printf("  %-8s %7s %9s %9s %13s %13s\n", "angle", "r", "rmse_deg", "bias_deg",
              "rmse-bias_deg", "smoothed_rmse");
  for (int c = 0; c < kColumns; ++c) {
    const ColumnScore& k = s.column[c];
    std::printf("  %-8s %7.4f %9.2f %9.2f %13.2f %13.2f\n", kColumnNames[c], k.r, k.rmse_deg,
                k.bias_deg, k.rmse_unbiased_deg, k.rmse_smoothed_deg);
  }
  if (s.through_calibration) {
    std::printf(
        "  joints undistorted through the clip's lens (analyze --calibration); without: "
        "r_min %.4f, worst joint RMSE %.2f deg\n",
        s.uncalibrated_r_min, s.uncalibrated_joint_rmse_max);
  }
  std::printf("  swaps: %d episodes (%d frames, identity wrong in %.2f%% of compared frames)\n",
              s.swap_episodes, s.swapped_frames, s.identity_error_pct);
  std::printf(
      "  fit: spearman %.3f against the frame's mean |thigh, shank, foot error| (legs as "
      "they fit best)\n",
      s.fit_spearman);
  std::printf("  cost: segmentation %.0f ns/frame, registration %.0f ns/frame, frame %.0f ns\n",
              s.segmentation_ns, s.registration_ns, s.segmentation_ns + s.registration_ns);
}

double lowest_limb_r(const ScenarioScore& s) {
  double r_min = 1;
  for (int c = 2; c < 8; ++c)
    r_min = std::min(r_min, s.column[c].r);
  return r_min;
}

double largest_joint_rmse_deg(const ScenarioScore& s) {
  double joint_max = 0;
  for (int c = 8; c < kColumns; ++c)
    joint_max = std::max(joint_max, s.column[c].rmse_deg);
  return joint_max;
}

void print_fit_line(const std::vector<ScenarioScore>& scores) {
  double identity_max = 0;
  double rho_worst = -1;
  std::vector<float> fit, error;
  for (const ScenarioScore& s : scores) {
    identity_max = std::max(identity_max, s.identity_error_pct);
    rho_worst = std::max(rho_worst, s.fit_spearman);
    fit.insert(fit.end(), s.fit_values.begin(), s.fit_values.end());
    error.insert(error.end(), s.frame_errors_deg.begin(), s.frame_errors_deg.end());
  }
  std::printf("tracking identity_error_pct=%.2f fit_spearman=%.3f fit_spearman_worst=%.3f\n",
              identity_max, spearman_rho(fit, error), scores.empty() ? 0.0 : rho_worst);
}

void print_final_line(const std::vector<ScenarioScore>& scores, long instr_per_frame) {
  double r_min = 1;
  double joint_max = 0;
  int swaps = 0;
  double valid_min = 100;
  for (const ScenarioScore& s : scores) {
    r_min = std::min(r_min, lowest_limb_r(s));
    joint_max = std::max(joint_max, largest_joint_rmse_deg(s));
    swaps += s.swap_episodes;
    valid_min = std::min(valid_min, s.valid_pct);
  }
  std::printf(
      "tracking r_min=%.4f joint_rmse_max_deg=%.2f swaps=%d valid_pct=%.1f "
      "instr_per_frame=%ld\n",
      r_min, joint_max, swaps, valid_min, instr_per_frame);
}

}  // namespace stridecam::bench::tracking
