// stridecam-bench tracking [--scenario NAME] [--set dev|tune|holdout [--only CLIP,...]] [--input
// seg|truth] [--frames N]
//                          [--clips DIR] [--clip DIR] [--particles P] [--iterations I] [--passes L]
//                          [--trunk-particles P] [--trunk-iterations I]
//                          [--range-search-interval N] [--range-search-particles P]
//                          [--range-search-iterations I]
//                          [--foot-particles P] [--foot-iterations I] [--fixed-budget]
//                          [--prior-px X] [--floor-weight W] [--pelvis-window D]
//                          [--calibration-frames N] [--seed S]
//                          [--facing auto|right|left] [--instr-per-frame N]
//
// The whole offline pipeline (luma -> segmentation -> registration) on the
// generator's scenarios, scored against its truth (real Fukuchi kinematics):
// per segment Pearson r, RMSE and bias; joint-angle RMSE; left/right swap
// episodes; valid-frame fraction; cost per frame. --input truth feeds the
// generator's true silhouettes instead of the segmenter's (isolates the
// tracker). Instructions come from tests/bench/callgrind_tracking.sh, which
// runs this under callgrind and passes the count back with --instr-per-frame.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <valgrind/callgrind.h>

#include "algo/pipeline/stance_foot_keep_out.hpp"
#include "algo/segment/segmenter.hpp"
#include "algo/track/tracker.hpp"
#include "drivers/camera/y4m_file_source.hpp"
#include "tests/bench/bench_commands.hpp"
#include "tests/bench/tracking_bench_io.hpp"
#include "tests/bench/tracking_bench_score.hpp"
#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
#include "algo/pipeline/tracked_undistortion.hpp"
#include "algo/pipeline/tracking_stages.hpp"
#include "tests/bench/analysis_bench_io.hpp"
#include "tests/bench/domain_sets.hpp"
#include "tests/synth/generator.hpp"
#endif

namespace stridecam::bench {

using namespace tracking;  // this benchmark's I/O and scoring helpers

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string scenario;  // empty: every scenario with masks
  std::string set;       // the domain's dev, tune or holdout set instead
  bool truth_input = false;
  int max_frames = 0;
#ifdef STRIDECAM_BENCH_CACHE_DIR
  std::filesystem::path clips = std::filesystem::path(STRIDECAM_BENCH_CACHE_DIR) / "tracking";
#else
  std::filesystem::path clips = "bench-clips";
#endif
  TrackerConfig tracker;
  long instr_per_frame = 0;
  bool callgrind = false;      // the script's run: nominal only, no table
  std::string only;            // --only a,b: just these clips of the set (comma-separated)
  std::filesystem::path clip;  // --clip DIR: one clip directory instead of a set
};

}  // namespace

struct Pipeline {
  Segmenter segmenter;
  Tracker tracker;
  StanceFootKeepOut stance_feet;  // as TrackingStages: the stance feet back to the segmenter
  std::vector<std::uint8_t> mask_small, luma_small;
  SilhouetteFrame frame;
  bool have_frame = false;
};

namespace {}  // namespace

// The two measured steps, out of line and outside the anonymous namespace so
// callgrind_tracking.sh can attribute instructions to them by name.
[[gnu::noinline]] void tracking_segment_step(Pipeline& p, ConstYuvView frame,
                                             ConstGrayView truth_mask, bool truth_input,
                                             int factor) {
  const ConstGrayView& luma = frame.y;
  p.have_frame = false;
  if (truth_input) {
    const int w = luma.width / factor;
    const int h = luma.height / factor;
    GrayView mask{p.mask_small.data(), w, h, w};
    GrayView small{p.luma_small.data(), w, h, w};
    reduce_mask(truth_mask, factor, mask);
    reduce_luma(luma, factor, small);
    p.frame = {mask, small, {}};
    p.have_frame = true;
    return;
  }
  Result<SegmentationFrame> r = p.segmenter.process(frame);
  if (r.is_ok() && r->phase == SegmentationPhase::kTracking) {
    p.frame = {r->silhouette, r->luma, r->silhouette_bits};
    p.have_frame = true;
  }
}

[[gnu::noinline]] PoseEstimate tracking_register_step(Pipeline& p) {
  if (!p.have_frame) return {};
  Result<PoseEstimate> r = p.tracker.track(p.frame);
  const bool posed = r.is_ok() && r->valid;
  p.stance_feet.update(posed ? &r.value() : nullptr, p.tracker.model(), p.segmenter);
  return r.is_ok() ? r.value() : PoseEstimate{};
}

namespace {

Status ensure_clip(const std::string& name, const std::filesystem::path& dir) {
  if (std::filesystem::exists(dir / "scene.json") && std::filesystem::exists(dir / "masks.y4m") &&
      std::filesystem::exists(dir / "video.y4m")) {
    return Status::ok();
  }
#if STRIDECAM_TRACKING_BENCH_NO_SYNTH
  // The callgrind build links no OpenCV (libhwy's start-up code uses rdtscp,
  // which valgrind cannot run): clips must be rendered by stridecam-bench first.
  (void)name;
  return Status::error(StatusCode::kNotFound, "no clip in %s: run stridecam-bench tracking first",
                       dir.c_str());
#else
  Result<synth::ClipOptions> options = synth::scenario_by_name(name);
  if (!options) return options.status();
  options->format = synth::VideoFormat::kY4m;
  options->write_masks = true;
  std::fprintf(stderr, "tracking bench: rendering %s ...\n", name.c_str());
  return synth::generate_clip(options.value(), dir);
#endif
}

#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
// The estimate as `analyze --calibration` reports it: joints (at `scale`
// times the processing size) undistorted, angles shifted with their axes.
PoseEstimate through_lens(const CameraCalibration& lens, Facing facing, float scale,
                          const PoseEstimate& e) {
  TrackedFrame t;
  t.valid = true;
  t.angles = e.angles;
  t.joints_px = anatomical_landmarks(e, scale);
  undistort_tracked_frames(lens, facing, std::span<TrackedFrame>(&t, 1));
  PoseEstimate out = e;
  out.angles = t.angles;
  out.joints = joint_angles_from(t.angles);
  return out;
}
#endif

Status run_clip(const std::string& name, const std::filesystem::path& dir, const Options& o,
                ScenarioScore* score) {
  SceneInfo scene;
  STRIDECAM_RETURN_IF_ERROR(read_scene_json(dir / "scene.json", &scene));
  std::vector<AngleRow> truth;
  STRIDECAM_RETURN_IF_ERROR(read_angles_csv(dir / "angles.csv", &truth));
  auto video = Y4mFileSource::open((dir / "video.y4m").string());
  if (!video) return video.status();
  auto masks = Y4mFileSource::open((dir / "masks.y4m").string());
  if (!masks) return masks.status();

  auto pipeline = std::make_unique<Pipeline>();
  SegmenterConfig seg_config;
  seg_config.frame_rate_hz = static_cast<float>(scene.fps);
  STRIDECAM_RETURN_IF_ERROR(pipeline->segmenter.configure(seg_config, scene.width, scene.height));
  const int factor = scene.width / pipeline->segmenter.processing_width();
  TrackerConfig tc = o.tracker;
  tc.width_px = o.truth_input ? scene.width / factor : pipeline->segmenter.processing_width();
  tc.height_px = o.truth_input ? scene.height / factor : pipeline->segmenter.processing_height();
  tc.fps = static_cast<float>(scene.fps);
  STRIDECAM_RETURN_IF_ERROR(pipeline->tracker.configure(tc));
  pipeline->mask_small.assign(static_cast<std::size_t>(tc.width_px * tc.height_px), 0);
  pipeline->luma_small.assign(pipeline->mask_small.size(), 0);

  score->name = name;
  ScoreInput input;
  input.facing_right_truth = scene.facing_right;
  input.fps = scene.fps;
#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
  const std::optional<CameraCalibration> lens = load_scene_lens(dir);
  ScoreInput recorded = input;  // a lens clip's figures without the calibration
#endif
  double seg_ns = 0;
  double reg_ns = 0;
  int timed = 0;
  ConstYuvView luma;
  ConstGrayView mask;
  for (std::size_t f = 0;
       f < truth.size() && next_frame(*video.value(), &luma) && next_luma(*masks.value(), &mask);
       ++f) {
    // Under callgrind: no clock reads (valgrind cannot run the vDSO's rdtscp),
    // and instructions are counted from the runner's first frame on.
    if (o.callgrind && static_cast<int>(f) == scene.empty_frames) CALLGRIND_START_INSTRUMENTATION;
    const auto t0 = o.callgrind ? Clock::time_point{} : Clock::now();
    tracking_segment_step(*pipeline, luma, mask, o.truth_input, factor);
    const auto t1 = o.callgrind ? Clock::time_point{} : Clock::now();
    const PoseEstimate e = tracking_register_step(*pipeline);
    const auto t2 = o.callgrind ? Clock::time_point{} : Clock::now();
    if (pipeline->tracker.has_model() && static_cast<int>(f) >= scene.empty_frames) {
      seg_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
      reg_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
      ++timed;
    }
#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
    if (lens) {
      recorded.add(truth[f], e);
      input.add(truth[f], e.valid ? through_lens(*lens, pipeline->tracker.facing(),
                                                 static_cast<float>(factor), e)
                                  : e);
    } else {
      input.add(truth[f], e);
    }
#else
    input.add(truth[f], e);
#endif
    if (o.max_frames > 0 && static_cast<int>(f) + 1 >= scene.empty_frames + o.max_frames) break;
  }
  if (o.callgrind) {
    CALLGRIND_STOP_INSTRUMENTATION;
    std::printf("callgrind frames=%d\n", static_cast<int>(input.truth.size()) - scene.empty_frames);
  }
  input.near_right = pipeline->tracker.facing() == Facing::kRight;
#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
  recorded.near_right = input.near_right;
  ScenarioScore without;  // first: STRIDECAM_BENCH_DUMP keeps the last one scored
  if (lens) score_scenario(recorded, &without);
#endif
  score_scenario(input, score);
#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
  if (lens) {
    score->through_calibration = true;
    score->uncalibrated_r_min = lowest_limb_r(without);
    score->uncalibrated_joint_rmse_max = largest_joint_rmse_deg(without);
  }
#endif
  score->segmentation_ns = timed > 0 ? seg_ns / timed : 0;
  score->registration_ns = timed > 0 ? reg_ns / timed : 0;
  score->facing_detected_right = pipeline->tracker.facing() == Facing::kRight;
  score->model_stature_px = pipeline->tracker.generated_stature_px();
  score->range_of_motion.add_truth(truth, tc.range_of_motion);
  score->range_of_motion.refused_frames = pipeline->tracker.out_of_range_frames();
  return Status::ok();
}

// The range-of-motion line, over every clip, just before the final line.
void print_range_of_motion_of(const std::vector<ScenarioScore>& scores) {
  RangeOfMotionTally all;
  for (const ScenarioScore& s : scores)
    all.merge(s.range_of_motion);
  print_range_of_motion(all);
}

Status run_scenario(const std::string& name, const Options& o, ScenarioScore* score) {
  const std::filesystem::path dir = o.clips / name;
  STRIDECAM_RETURN_IF_ERROR(ensure_clip(name, dir));
  return run_clip(name, dir, o, score);
}

#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
// The set's table and final line over `chosen` (named `title` in the table).
int run_clips(const std::vector<SetClip>& chosen, const std::string& title, const Options& o) {
  std::vector<ScenarioScore> scores;
  std::vector<double> r_min, valid, swaps;
  for (const SetClip& c : chosen) {
    ScenarioScore s;
    const UnpackedClip unpacked(c);
    const Status status =
        unpacked.status().is_ok() ? run_clip(c.name, c.dir, o, &s) : unpacked.status();
    if (!status.is_ok()) {
      std::fprintf(stderr, "tracking bench: %s: %.*s\n", c.name.c_str(),
                   static_cast<int>(status.message().size()), status.message().data());
      return 1;
    }
    print_scenario(s, o.truth_input ? "truth masks" : "segmentation");
    r_min.push_back(lowest_limb_r(s));
    valid.push_back(s.valid_pct);
    swaps.push_back(s.swap_episodes);
    scores.push_back(s);
  }
  std::printf("%s (%s):\n", title.c_str(), o.truth_input ? "truth masks" : "segmentation");
  std::printf("  %-11s %-13s %-11s %-6s %-12s %8s %6s %7s %8s %9s %6s\n", "clip", "trial",
              "encoding", "scene", "body", "valid_%", "swaps", "ident_%", "r_min", "joint_max",
              "fit_rho");
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const SetClip& c = chosen[i];
    std::printf("  %-11s %-13s %-11s %-6s %-12s %8.1f %6d %7.2f %8.4f %9.2f %6.3f\n",
                c.name.c_str(), c.trial.c_str(), c.encoding.c_str(), c.scene_kind.c_str(),
                c.body_kind.c_str(), scores[i].valid_pct, scores[i].swap_episodes,
                scores[i].identity_error_pct, r_min[i], largest_joint_rmse_deg(scores[i]),
                scores[i].fit_spearman);
  }
  print_axis_breakdown(chosen, r_min, "r_min", true);
  print_axis_breakdown(chosen, valid, "valid_%", true);
  print_axis_breakdown(chosen, swaps, "swaps", false);
  print_fit_line(scores);
  print_range_of_motion_of(scores);
  print_final_line(scores, o.instr_per_frame);
  return 0;
}

int run_set(const Options& o) {
  auto clips = prepare_set(o.set);
  if (!clips) {
    std::fprintf(stderr, "tracking bench: %.*s\n",
                 static_cast<int>(clips.status().message().size()),
                 clips.status().message().data());
    return 1;
  }
  std::vector<SetClip> chosen;
  for (const SetClip& c : clips.value()) {
    if (o.only.empty() || ("," + o.only + ",").find("," + c.name + ",") != std::string::npos)
      chosen.push_back(c);
  }
  return run_clips(chosen, "set " + o.set, o);
}

int run_clip_dir(const Options& o) {
  if (!std::filesystem::is_directory(o.clip)) {
    std::fprintf(stderr, "tracking bench: --clip %s is not a directory\n", o.clip.c_str());
    return 1;
  }
  const SetClip clip = clip_of_directory(o.clip);
  return run_clips({clip}, "clip " + clip.name, o);
}
#endif

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {  // argv[0] is "tracking"
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--callgrind") {
      o->callgrind = true;
      continue;
    }
    if (a == "--no-continuity-swap") {
      o->tracker.continuity_swap_check = false;
      continue;
    }
    if (a == "--fixed-budget") {  // the 120 fps budget at any frame rate
      o->tracker.budget_per_frame_period = false;
      continue;
    }
    if (v == nullptr) return false;
    ++i;
    if (a == "--scenario")
      o->scenario = v;
    else if (a == "--set")
      o->set = v;
    else if (a == "--only")
      o->only = v;
    else if (a == "--shading-weight")
      o->tracker.leg_identity_shading_weight = static_cast<float>(std::atof(v));
    else if (a == "--identity-memory")
      o->tracker.leg_identity_memory_s = static_cast<float>(std::atof(v));
    else if (a == "--input")
      o->truth_input = std::strcmp(v, "truth") == 0;
    else if (a == "--frames")
      o->max_frames = std::atoi(v);
    else if (a == "--clips")
      o->clips = v;
    else if (a == "--clip")
      o->clip = v;
    else if (a == "--particles")
      o->tracker.particles = std::atoi(v);
    else if (a == "--iterations")
      o->tracker.iterations = std::atoi(v);
    else if (a == "--trunk-particles")
      o->tracker.trunk_particles = std::atoi(v);
    else if (a == "--trunk-iterations")
      o->tracker.trunk_iterations = std::atoi(v);
    else if (a == "--range-search-interval")
      o->tracker.range_search_interval_frames = std::atoi(v);
    else if (a == "--range-search-particles")
      o->tracker.range_search_particles = std::atoi(v);
    else if (a == "--range-search-iterations")
      o->tracker.range_search_iterations = std::atoi(v);
    else if (a == "--foot-particles")
      o->tracker.foot_particles = std::atoi(v);
    else if (a == "--foot-iterations")
      o->tracker.foot_iterations = std::atoi(v);
    else if (a == "--passes")
      o->tracker.leg_passes = std::atoi(v);
    else if (a == "--overlap")
      o->tracker.leg_overlap_weight = static_cast<float>(std::atof(v));
    else if (a == "--prior-px")
      o->tracker.prior_px = static_cast<float>(std::atof(v));
    else if (a == "--floor-weight")
      o->tracker.floor_weight = std::atoi(v);
    else if (a == "--pelvis-window")
      o->tracker.pelvis_window_deg = static_cast<float>(std::atof(v));
    else if (a == "--calibration-frames")
      o->tracker.calibration_frames = std::atoi(v);
    else if (a == "--seed")
      o->tracker.seed = static_cast<std::uint64_t>(std::atoll(v));
    else if (a == "--instr-per-frame")
      o->instr_per_frame = std::atol(v);
    else if (a == "--facing") {
      o->tracker.facing = std::strcmp(v, "right") == 0  ? FacingChoice::kRight
                          : std::strcmp(v, "left") == 0 ? FacingChoice::kLeft
                                                        : FacingChoice::kAuto;
    } else
      return false;
  }
  return true;
}

}  // namespace

int run_tracking_bench(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) {
    std::fprintf(
        stderr,
        "usage: stridecam-bench tracking [--scenario NAME] [--input seg|truth] "
        "[--frames N] [--clips DIR] [--clip DIR] [--particles P] [--iterations I] [--passes L] "
        "[--trunk-particles P] [--trunk-iterations I] [--range-search-interval N] "
        "[--range-search-particles P] [--range-search-iterations I] "
        "[--foot-particles P] [--foot-iterations I] [--fixed-budget] "
        "[--prior-px X] [--floor-weight W] [--pelvis-window D] [--calibration-frames N] "
        "[--seed S] [--facing auto|right|left] [--instr-per-frame N] "
        "[--set dev|tune|holdout]\n");
    return 2;
  }
#if !STRIDECAM_TRACKING_BENCH_NO_SYNTH
  if (!o.clip.empty()) {
    if (!o.set.empty() || !o.scenario.empty() || o.callgrind) {
      std::fprintf(stderr,
                   "tracking bench: --clip goes alone, without --set, --scenario or --callgrind\n");
      return 2;
    }
    return run_clip_dir(o);
  }
  // Neither a scenario nor a set: the domain's holdout set (issue 22).
  if (o.set.empty() && o.scenario.empty() && !o.callgrind) o.set = "holdout";
  if (!o.set.empty() && !o.callgrind) return run_set(o);
#endif
  std::vector<std::string> names;
  if (o.callgrind) {
    names = {o.scenario.empty() ? "nominal" : o.scenario};
  } else if (!o.scenario.empty() && o.scenario != "all") {
    names = {o.scenario};
  } else {
    names = {"nominal", "low-contrast", "lighting-drift", "facing-left", "60fps", "1080p-wide"};
  }
  std::vector<ScenarioScore> scores;
  for (const std::string& name : names) {
    ScenarioScore s;
    const Status status = run_scenario(name, o, &s);
    if (!status.is_ok()) {
      std::fprintf(stderr, "tracking bench: %s: %.*s\n", name.c_str(),
                   static_cast<int>(status.message().size()), status.message().data());
      return 1;
    }
    if (!o.callgrind) print_scenario(s, o.truth_input ? "truth masks" : "segmentation");
    scores.push_back(s);
  }
  if (o.callgrind) return 0;
  print_fit_line(scores);
  print_range_of_motion_of(scores);
  print_final_line(scores, o.instr_per_frame);
  return 0;
}

}  // namespace stridecam::bench
