// stridecam-bench analysis: the gait analysis (smoothing, events, stride
// parameters) against a generated clip's truth (force-plate events of the
// real RBDS001 trial, exact joint positions and angles).
//
// The input is either the clip's video through the segmenter and the tracker
// (--input tracker, the default) or the clip's TRUTH joints and angles with documented
// noise: joints +- N(0, joint_noise_px) per coordinate, angles as
// tests/algo/gait/tracking_noise.hpp (2.5 deg jitter, 2 % gross errors of
// 10 deg, 1 % dropouts of 1-5 frames). The output says which on its first
// line. Per scenario, a `live` line scores the device's live detector on the
// same frames.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <string>

#include "algo/gait/gait_analysis.hpp"
#include "algo/gait/series_smoother.hpp"
#include "algo/pipeline/tracked_undistortion.hpp"
#include "algo/track/tracker_config.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"
#include "tests/algo/gait/tracking_noise.hpp"
#include "tests/bench/analysis_bench_io.hpp"
#include "tests/bench/analysis_bench_live.hpp"
#include "tests/bench/analysis_bench_tracker.hpp"
#include "tests/bench/bench_commands.hpp"
#include "tests/bench/domain_sets.hpp"
#include "tests/synth/generator.hpp"

namespace stridecam::bench {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::string scenario = "nominal";
  double seconds = 12;
  double joint_noise_px = 0.5;
  double angle_noise_deg = 2.5;
  unsigned seed = 1;
  std::uint64_t tracker_seed = TrackerConfig{}.seed;
  bool tracker_input = true;  // --input truth: the clip's truth joints with simulated noise
  std::string set;            // the domain's dev, tune or holdout set instead of a scenario
  fs::path clip_dir;          // a set's clip (already rendered)
};

struct ScenarioResult {
  double event_mae_ms = 0;
  int missed = 0, false_events = 0;
  double stride_freq_err_pct = 0, contact_err_pct = 0, flight_err_pct = 0, duty_err_pct = 0;
  double stride_len_err_pct = 0, stride_len_est_err_pct = 0, stride_len_height_err_pct = 0;
  double raw_rmse_deg = 0, smoothed_rmse_deg = 0;
};

Result<fs::path> clip_for(const BenchOptions& o) {
  const fs::path dir = fs::path(STRIDECAM_BENCH_CACHE_DIR) / "analysis" /
                       (o.scenario + "-" + std::to_string(static_cast<int>(o.seconds)) + "s" +
                        (o.tracker_input ? "-y4m" : ""));
  if (fs::exists(dir / "summary.json") && fs::exists(dir / "joints.csv") &&
      (!o.tracker_input || fs::exists(dir / "video.y4m")))
    return dir;
  auto options = synth::scenario_by_name(o.scenario);
  if (!options) return options.status();
  options->seconds = o.seconds;
  options->write_masks = false;
  options->format = o.tracker_input ? synth::VideoFormat::kY4m : synth::VideoFormat::kMp4;
  STRIDECAM_RETURN_IF_ERROR(synth::generate_clip(options.value(), dir));
  return dir;
}

std::vector<TrackedFrame> with_tracking_noise(const std::vector<TrackedFrame>& truth,
                                              const BenchOptions& o) {
  std::vector<TrackedFrame> out = truth;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> joint(0, o.joint_noise_px);
  for (TrackedFrame& f : out)
    for (PixelPoint& p : f.joints_px) {
      p.x += static_cast<float>(joint(rng));
      p.y += static_cast<float>(joint(rng));
    }
  // Angle noise per channel, with one shared dropout pattern (a lost frame loses all).
  std::vector<double> values(truth.size()), noisy;
  std::vector<std::uint8_t> valid;
  testing::TrackingNoise noise;
  noise.sigma_deg = o.angle_noise_deg;
  noise.seed = o.seed;
  for (int c = 0; c < kSegmentAngleChannels; ++c) {
    for (std::size_t i = 0; i < out.size(); ++i)
      values[i] = segment_angle(out[i].angles, c);
    noise.seed = o.seed * 100 + static_cast<unsigned>(c);
    testing::corrupt(values, noise, noisy, valid);
    for (std::size_t i = 0; i < out.size(); ++i)
      segment_angle(out[i].angles, c) = static_cast<float>(noisy[i]);
  }
  std::mt19937 drop_rng(o.seed + 7);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i].valid && u(drop_rng) < 0.01)
      for (std::size_t k = i; k < std::min(out.size(), i + 3); ++k)
        out[k].valid = false;
  return out;
}

double joint_rmse(const std::vector<TrackedFrame>& truth, const std::vector<SegmentAngles>& est,
                  const std::vector<std::uint8_t>& est_valid) {
  double ss = 0;
  int n = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!truth[i].valid || !est_valid[i]) continue;
    const JointAngles t = joint_angles_from(truth[i].angles), e = joint_angles_from(est[i]);
    for (int s = 0; s < 2; ++s) {
      for (double d : {t.hip_deg[s] - e.hip_deg[s], t.knee_deg[s] - e.knee_deg[s],
                       t.ankle_deg[s] - e.ankle_deg[s]}) {
        ss += d * d;
        ++n;
      }
    }
  }
  return std::sqrt(ss / std::max(n, 1));
}

double pct(double found, double truth) {
  return 100.0 * std::abs(found - truth) / truth;
}

// The parameters of the clip as a user without a calibration would get them
// (its events as the distorted joints give them).
void print_uncalibrated(const std::vector<TrackedFrame>& tracked, const AnalysisTruth& truth,
                        std::optional<double> scene_slope) {
  AnalysisScene scene;
  scene.scene_slope = scene_slope;
  scene.fps = truth.fps;
  scene.belt_speed_mps = truth.belt_speed_mps;
  auto r = analyze_gait(tracked, scene);
  if (!r) return;
  const auto m = testing::match_events(truth.events, r->events, 0.06, 0.0,
                                       static_cast<double>(truth.frames.size()) / truth.fps);
  std::printf(
      "  without the calibration: MAE %5.2f ms, missed %d, false %d, contact %.2f%%, flight "
      "%.2f%%\n",
      1e3 * m.mae_s(), m.missed, m.false_events,
      pct(r->all.contact_time_s.mean, truth.summary.at("contact_time_s")),
      pct(r->all.flight_time_s.mean, truth.summary.at("flight_time_s")));
}

Result<ScenarioResult> run_scenario(const BenchOptions& o) {
  auto dir = o.clip_dir.empty() ? clip_for(o) : Result<fs::path>(o.clip_dir);
  if (!dir) return dir.status();
  AnalysisTruth truth;
  STRIDECAM_RETURN_IF_ERROR(load_analysis_truth(dir.value(), &truth));
  std::vector<TrackedFrame> tracked;
  // The belt's slope from the empty scene, as `analyze` takes it (not with a
  // lens calibration, whose undistorted feet give it).
  std::optional<double> scene_slope;
  if (o.tracker_input) {
    auto t = track_clip(dir.value(), truth.fps, truth.width, truth.height, o.tracker_seed);
    if (!t) return t.status();
    tracked = std::move(t->frames);
    tracked.resize(truth.frames.size());
    // A wide lens is calibrated, as `analyze --calibration` undistorts the tracked joints.
    if (truth.lens) {
      print_uncalibrated(tracked, truth, t->belt_slope);
      undistort_tracked_frames(*truth.lens, t->facing, tracked);
    } else {
      scene_slope = t->belt_slope;
    }
  } else {
    tracked = with_tracking_noise(truth.frames, o);
    // The truth joints are where the lens imaged them; the truth angles are
    // already the running plane's.
    if (truth.lens) {
      for (TrackedFrame& f : tracked)
        undistort_joints(*truth.lens, f);
    }
  }
  ScenarioResult r;

  std::vector<SegmentAngles> raw(tracked.size());
  std::vector<std::uint8_t> raw_valid(tracked.size());
  for (std::size_t i = 0; i < tracked.size(); ++i) {
    raw[i] = tracked[i].angles;
    raw_valid[i] = tracked[i].valid;
  }
  r.raw_rmse_deg = joint_rmse(truth.frames, raw, raw_valid);

  AnalysisScene scene;
  scene.fps = truth.fps;
  scene.belt_speed_mps = truth.belt_speed_mps;
  scene.scene_slope = scene_slope;
  auto given = analyze_gait(tracked, scene);
  if (!given) return given.status();
  std::vector<std::uint8_t> tracked_smoothed(tracked.size());
  for (std::size_t i = 0; i < tracked.size(); ++i)
    tracked_smoothed[i] = tracked[i].valid && given->angles_valid[i];
  r.smoothed_rmse_deg = joint_rmse(truth.frames, given->angles, tracked_smoothed);

  const auto m = testing::match_events(truth.events, given->events, 0.06, 0.0,
                                       static_cast<double>(truth.frames.size()) / truth.fps);
  r.event_mae_ms = 1e3 * m.mae_s();
  if (std::getenv("ANALYSIS_BENCH_EVENTS")) {
    for (const GaitEvent& e : given->events)
      std::printf("found %c %s %.4f\n", e.side == kRight ? 'r' : 'l',
                  e.type == GaitEventType::kFootStrike ? "FS" : "TO", e.time_s);
  }
  for (const GaitEventType type : {GaitEventType::kFootStrike, GaitEventType::kToeOff}) {
    std::vector<GaitEvent> t, f;
    for (const GaitEvent& e : truth.events)
      if (e.type == type) t.push_back(e);
    for (const GaitEvent& e : given->events)
      if (e.type == type) f.push_back(e);
    const auto one = testing::match_events(t, f, 0.06, 0.0, 1e9);
    std::printf("  %-11s MAE %5.2f ms, bias %+5.2f ms, missed %d, false %d\n",
                type == GaitEventType::kFootStrike ? "foot strike" : "toe-off", 1e3 * one.mae_s(),
                1e3 * one.mean_s(), one.missed, one.false_events);
  }
  const LiveEventsScore live = score_live_events(
      tracked, truth.fps, truth.events, static_cast<double>(truth.frames.size()) / truth.fps);
  std::printf(
      "  live        MAE %5.2f ms (strikes %+5.2f, toe-offs %+5.2f ms bias), missed %d, "
      "false %d, from %.2f s (the device's detector)\n",
      1e3 * live.all.mae_s(), 1e3 * live.strikes.mean_s(), 1e3 * live.toe_offs.mean_s(),
      live.all.missed, live.all.false_events, live.from_s);
  r.missed = m.missed;
  r.false_events = m.false_events;
  r.stride_freq_err_pct =
      pct(given->all.stride_frequency_hz.mean, truth.summary["stride_frequency_hz"]);
  r.contact_err_pct = pct(given->all.contact_time_s.mean, truth.summary["contact_time_s"]);
  r.flight_err_pct = pct(given->all.flight_time_s.mean, truth.summary["flight_time_s"]);
  r.duty_err_pct = pct(given->all.duty_factor.mean, truth.summary["duty_factor"]);
  r.stride_len_err_pct = pct(given->all.stride_length_m.mean, truth.summary["stride_length_m"]);

  AnalysisScene calibrated;
  calibrated.scene_slope = scene_slope;
  calibrated.fps = truth.fps;
  calibrated.px_per_m = truth.px_per_m;
  auto est = analyze_gait(tracked, calibrated);
  if (!est) return est.status();
  r.stride_len_est_err_pct = pct(est->all.stride_length_m.mean, truth.summary["stride_length_m"]);

  AnalysisScene by_height;
  by_height.scene_slope = scene_slope;
  by_height.fps = truth.fps;
  by_height.subject_height_m = truth.subject_height_m;
  auto height = analyze_gait(tracked, by_height);
  if (!height) return height.status();
  r.stride_len_height_err_pct =
      pct(height->all.stride_length_m.mean, truth.summary["stride_length_m"]);

  std::printf(
      "%-15s events %3zu/%3zu  MAE %5.2f ms (bias %+5.2f)  missed %d false %d | "
      "f %+.2f%%  contact %.2f%%  flight %.2f%%  duty %.2f%%  L(given) %.2f%%  L(calibration, "
      "%.3f m/s) %.2f%%  L(height, %.3f m/s, %.0f vs %.0f px/m) %.2f%% | joint RMSE raw "
      "%.2f deg, smoothed %.2f deg | belt %.1f px (truth %.1f), roll %+.2f deg (truth %+.2f)\n",
      o.scenario.c_str(), m.errors_s.size(), truth.events.size(), r.event_mae_ms, 1e3 * m.mean_s(),
      r.missed, r.false_events,
      100 * (given->all.stride_frequency_hz.mean / truth.summary["stride_frequency_hz"] - 1),
      r.contact_err_pct, r.flight_err_pct, r.duty_err_pct, r.stride_len_err_pct,
      est->belt_speed_mps, r.stride_len_est_err_pct, height->belt_speed_mps, height->px_per_m,
      truth.px_per_m, r.stride_len_height_err_pct, r.raw_rmse_deg, r.smoothed_rmse_deg,
      given->belt_line_y_px, truth.belt_line_y_px, belt_roll_deg(*given), truth.camera_roll_deg);
  return r;
}

int usage() {
  std::fprintf(
      stderr,
      "usage: stridecam-bench analysis [--scenario NAME|all] [--seconds S] "
      "[--input tracker|truth] [--joint-noise-px X] [--angle-noise-deg X] [--seed N]\n"
      "                                [--tracker-seed S] [--set dev|tune|holdout | --clip DIR]\n"
      "  --clip DIR        one rendered clip of a set (stridecam-synth --set tuneN --only ...)\n"
      "  --seed N          the simulated noise's seed (--input truth)\n"
      "  --tracker-seed S  the tracker's random sequence (--input tracker; default %llu)\n",
      static_cast<unsigned long long>(TrackerConfig{}.seed));
  return 2;
}

}  // namespace

int run_analysis_bench(int argc, char** argv) {
  BenchOptions o;
  bool scenario_given = false;
  std::filesystem::path clip;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();
    const char* v = argv[++i];
    if (a == "--scenario")
      o.scenario = v, scenario_given = true;
    else if (a == "--set")
      o.set = v;
    else if (a == "--clip")
      clip = v;
    else if (a == "--seconds")
      o.seconds = std::atof(v);
    else if (a == "--joint-noise-px")
      o.joint_noise_px = std::atof(v);
    else if (a == "--angle-noise-deg")
      o.angle_noise_deg = std::atof(v);
    else if (a == "--input" && (std::strcmp(v, "truth") == 0 || std::strcmp(v, "tracker") == 0))
      o.tracker_input = std::strcmp(v, "tracker") == 0;
    else if (a == "--seed")
      o.seed = static_cast<unsigned>(std::atoi(v));
    else if (a == "--tracker-seed" && std::strspn(v, "0123456789") == std::strlen(v) &&
             std::strtoull(v, nullptr, 10) > 0)
      o.tracker_seed = std::strtoull(v, nullptr, 10);
    else
      return usage();
  }
  if (!clip.empty() && (scenario_given || !o.set.empty())) {
    std::fprintf(stderr, "stridecam-bench analysis: --clip goes without --set and --scenario\n");
    return 2;
  }
  if (!clip.empty() && !std::filesystem::is_directory(clip)) {
    std::fprintf(stderr, "stridecam-bench analysis: --clip %s is not a directory\n", clip.c_str());
    return 1;
  }
  // Neither a scenario, a set nor a clip: the domain's holdout set (issue 22).
  if (!scenario_given && o.set.empty() && clip.empty()) o.set = "holdout";
  if (o.tracker_input) {
    std::printf(
        "input: the generator's video through the segmenter and the tracker (real "
        "tracking output, no added noise)\n");
  } else {
    std::printf(
        "input: generator TRUTH joints and angles + simulated tracking noise (joints "
        "N(0, %.2f px), angles %.1f deg jitter, 2%% gross errors, 1%% dropouts); the "
        "tracker is not in this measurement\n",
        o.joint_noise_px, o.angle_noise_deg);
  }
  std::vector<std::string> names;
  std::vector<SetClip> set_clips;
  std::string title = "set " + o.set;
  if (!clip.empty()) {
    set_clips.push_back(clip_of_directory(clip));
    names.push_back(set_clips.back().name);
    title = "clip " + set_clips.back().name;
  } else if (!o.set.empty()) {
    auto clips = prepare_set(o.set);
    if (!clips) {
      std::fprintf(stderr, "stridecam-bench analysis: %.*s\n",
                   static_cast<int>(clips.status().message().size()),
                   clips.status().message().data());
      return 1;
    }
    set_clips = clips.value();
    for (const SetClip& c : set_clips)
      names.push_back(c.name);
  } else if (o.scenario == "all") {
    for (const auto& s : synth::scenarios())
      names.push_back(s.name);
  } else {
    names.push_back(o.scenario);
  }
  ScenarioResult worst;
  int count = 0;
  double mae_sum = 0;
  std::vector<ScenarioResult> results;
  int failed_clips = 0;
  for (const std::string& name : names) {
    BenchOptions one = o;
    one.scenario = name;
    std::optional<UnpackedClip> unpacked;
    if (!set_clips.empty()) {
      one.clip_dir = set_clips[results.size()].dir;
      unpacked.emplace(set_clips[results.size()]);
    }
    auto r = unpacked && !unpacked->status().is_ok() ? Result<ScenarioResult>(unpacked->status())
                                                     : run_scenario(one);
    if (!r) {
      std::fprintf(stderr, "stridecam-bench analysis: %s: %.*s\n", name.c_str(),
                   static_cast<int>(r.status().message().size()), r.status().message().data());
      AnalysisTruth truth;
      if (set_clips.empty() || !load_analysis_truth(one.clip_dir, &truth)) return 1;
      // A set's clip the pipeline gives up on: every event missed, no MAE.
      ScenarioResult failed;
      failed.event_mae_ms = std::nan("");
      failed.missed = static_cast<int>(truth.events.size());
      results.push_back(failed);
      worst.missed += failed.missed;
      ++failed_clips;
      continue;
    }
    results.push_back(r.value());
    if (set_clips.empty() || std::isfinite(r->event_mae_ms)) {  // NaN: no event matched
      ++count;
      mae_sum += r->event_mae_ms;
    } else {
      ++failed_clips;
    }
    worst.missed += r->missed;
    worst.false_events += r->false_events;
    worst.stride_freq_err_pct = std::max(worst.stride_freq_err_pct, r->stride_freq_err_pct);
    worst.contact_err_pct = std::max(worst.contact_err_pct, r->contact_err_pct);
    worst.flight_err_pct = std::max(worst.flight_err_pct, r->flight_err_pct);
    worst.duty_err_pct = std::max(worst.duty_err_pct, r->duty_err_pct);
    worst.stride_len_err_pct = std::max(worst.stride_len_err_pct, r->stride_len_err_pct);
    worst.stride_len_est_err_pct =
        std::max(worst.stride_len_est_err_pct, r->stride_len_est_err_pct);
  }
  if (!set_clips.empty()) {
    std::printf("%s:\n  %-11s %-13s %-11s %-6s %-12s %8s %6s %6s %9s %9s\n", title.c_str(), "clip",
                "trial", "encoding", "scene", "body", "mae_ms", "missed", "false", "contact_%",
                "flight_%");
    std::vector<double> mae;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const SetClip& c = set_clips[i];
      const ScenarioResult& r = results[i];
      std::printf("  %-11s %-13s %-11s %-6s %-12s %8.2f %6d %6d %9.2f %9.2f\n", c.name.c_str(),
                  c.trial.c_str(), c.encoding.c_str(), c.scene_kind.c_str(), c.body_kind.c_str(),
                  r.event_mae_ms, r.missed, r.false_events, r.contact_err_pct, r.flight_err_pct);
      mae.push_back(r.event_mae_ms);
    }
    print_axis_breakdown(set_clips, mae, "event_mae_ms", false);
    std::printf(
        "  %d of %zu clips gave no analysis or matched no event (their events count as missed; "
        "MAE is the mean over the others)\n",
        failed_clips, set_clips.size());
  }
  if (count > 1) {
    std::printf("(all scenarios: mean MAE, summed counts, worst errors; duty factor %.2f%%)\n",
                worst.duty_err_pct);
  }
  std::printf(
      "analysis event_mae_ms=%.2f missed=%d false=%d stride_freq_err_pct=%.2f "
      "contact_err_pct=%.2f flight_err_pct=%.2f stride_len_err_pct=%.2f "
      "stride_len_est_err_pct=%.2f\n",
      count > 0 ? mae_sum / count : std::nan(""), worst.missed, worst.false_events,
      worst.stride_freq_err_pct, worst.contact_err_pct, worst.flight_err_pct,
      worst.stride_len_err_pct, worst.stride_len_est_err_pct);
  return 0;
}

}  // namespace stridecam::bench
