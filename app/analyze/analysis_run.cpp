#include "app/analyze/analysis_run.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "algo/pipeline/tracked_undistortion.hpp"
#include "app/analyze/frame_tracking.hpp"
#include "app/analyze/gait_outputs.hpp"
#include "app/calibrate/camera_calibration.hpp"
#include "drivers/camera/open_video.hpp"
#include "drivers/storage/atomic_file.hpp"
#include "drivers/storage/staged_directory.hpp"
#if defined(STRIDECAM_OFFLINE_TOOLS)
#include "app/analyze/background_image.hpp"
#endif

namespace stridecam {
namespace {

// --background: an empty-treadmill picture at the video's size (host builds).
Status load_background(const std::string& path, const VideoInfo& video, FrameTracking& tracking) {
#if defined(STRIDECAM_OFFLINE_TOOLS)
  BackgroundImage image;
  STRIDECAM_RETURN_IF_ERROR(image.read(path));
  const ConstYuvView frame = image.frame();
  if (!frame.y.same_size(video.width, video.height)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "background image '%s' is %dx%d but the video is %dx%d", path.c_str(),
                         frame.y.width, frame.y.height, video.width, video.height);
  }
  return tracking.set_background(frame);
#else
  (void)video;
  (void)tracking;
  return Status::error(StatusCode::kInvalidArgument,
                       "--background '%s' needs image files, which this build cannot read",
                       path.c_str());
#endif
}

// Below this fraction of tracked frames a background from the clip is taken
// to have absorbed the runner (the outdoor clip: 31 of 47; a treadmill clip
// without empty frames: 0).
constexpr double kMinTrackedFractionWithClipBackground = 0.25;

// A clip that starts with the runner in view (a runner filmed passing by, not
// on a treadmill): frames from across it give the background, each pixel's
// median (Segmenter::add_background_sample). Its last frame alone, as before,
// left her tracked in 1 of 47 frames of the bundled outdoor clip: a
// compressed clip's grain drifts by a few levels from frame to frame.
Status learn_background_from_clip(const AnalyzeOptions& options, FrameTracking& tracking) {
  auto opened = open_video(options.video_path, options.fps_override);
  if (!opened) return opened.status();
  Frame frame;
  for (;;) {
    const Status s = opened.value()->next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    if (!s) return s;
    STRIDECAM_RETURN_IF_ERROR(tracking.add_background_sample(frame.yuv()));
  }
  return tracking.set_background_from_samples();
}

constexpr const char* kBodyModelFile = "body_model.txt";

Status write_model_file(const std::string& dir, const std::string& text) {
  if (text.empty()) return Status::ok();
  AtomicFile file;
  STRIDECAM_RETURN_IF_ERROR(file.open(dir, kBodyModelFile));
  STRIDECAM_RETURN_IF_ERROR(file.write(text));
  return file.commit();
}

// What the analysis reads, checked before any frame is, in the order a user
// learns of a problem: the output directory, the calibration, the video, the
// tracking's set-up, the --background image, the calibration's fit.
struct AnalysisInputs {
  std::optional<CameraCalibration> calibration;
  std::unique_ptr<FrameSource> source;
  VideoInfo info;
  // The whole result set is written here and replaces --out's content at once.
  StagedDirectory out;
  std::string overlay_path;  // --overlay, moved into the staged set when it is inside --out
};

bool same_directory(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  return std::filesystem::weakly_canonical(std::filesystem::absolute(a, ec), ec) ==
         std::filesystem::weakly_canonical(std::filesystem::absolute(b, ec), ec);
}

// The staged output directory: --out may hold only what analyze writes there
// (the previous run's set), which the new set replaces whole.
Status open_output(const AnalyzeOptions& options, AnalysisInputs& in) {
  std::vector<std::string_view> own(std::begin(kGaitOutputFiles), std::end(kGaitOutputFiles));
  own.push_back(kBodyModelFile);
  const std::filesystem::path overlay(options.overlay_path);
  const std::string overlay_name = overlay.filename().string();
  const bool overlay_inside =
      !options.overlay_path.empty() &&
      same_directory(overlay.parent_path().empty() ? "." : overlay.parent_path(), options.out_dir);
  if (overlay_inside) own.push_back(overlay_name);
  STRIDECAM_RETURN_IF_ERROR(in.out.open(options.out_dir, own));
  in.overlay_path =
      overlay_inside ? in.out.staging_path() + "/" + overlay_name : options.overlay_path;
  return Status::ok();
}

Status open_inputs(const AnalyzeOptions& options, AnalysisInputs& in, FrameTracking& tracking) {
  // Output first: a run that cannot write should fail before minutes of work.
  STRIDECAM_RETURN_IF_ERROR(open_output(options, in));
  if (!options.calibration_path.empty()) {
    auto loaded = load_calibration(options.calibration_path);
    if (!loaded) return loaded.status();
    in.calibration = *loaded;
  }
  auto opened = open_video(options.video_path, options.fps_override);
  if (!opened) return opened.status();
  in.source = std::move(opened.value());
  in.info = in.source->info();
  STRIDECAM_RETURN_IF_ERROR(
      tracking.configure(options, in.info.width, in.info.height, in.info.fps));
  if (!options.background_path.empty()) {
    STRIDECAM_RETURN_IF_ERROR(load_background(options.background_path, in.info, tracking));
  }
  if (in.calibration) {
    STRIDECAM_RETURN_IF_ERROR(
        check_calibration_fits(*in.calibration, in.info.width, in.info.height));
  }
  return Status::ok();
}

// The cheap pre-pass that decides where the background comes from: the
// clip's first frames through the segmentation's learning phase only, until
// the empty treadmill is learned. Ok when it is (or the video holds no
// frames: the analysis says so); kFailedPrecondition, with the reason a user
// is told if a background from the clip fails too, when the clip has no
// empty lead-in; any other error as reading the video met it.
Status find_empty_lead_in(const AnalyzeOptions& options, const VideoInfo& info) {
  auto opened = open_video(options.video_path, options.fps_override);
  if (!opened) return opened.status();
  FrameTracking probe;
  STRIDECAM_RETURN_IF_ERROR(probe.configure(options, info.width, info.height, info.fps));
  std::vector<TrackedFrame> scratch;
  Frame frame;
  long long frames = 0;
  for (;; ++frames) {
    const Status s = opened.value()->next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    if (!s) return s;
    STRIDECAM_RETURN_IF_ERROR(probe.process(frame.yuv(), scratch));
    if (probe.learned_background()) return Status::ok();
    scratch.clear();
  }
  if (frames == 0) return Status::ok();
  return Status::error(StatusCode::kFailedPrecondition,
                       "the video ends before the empty background was learned (%lld frames)",
                       frames);
}

// Whether a background from the clip let the runner be tracked: below
// kMinTrackedFractionWithClipBackground of the frames it is taken to hold her.
bool clip_background_tracks(const std::vector<TrackedFrame>& tracked) {
  // A runner who stays on the same pixels (a treadmill) is part of the
  // clip's median: then almost nothing is tracked, and the remedy is an
  // empty-treadmill image, not a verdict on the runner.
  const auto valid =
      std::count_if(tracked.begin(), tracked.end(), [](const TrackedFrame& t) { return t.valid; });
  return static_cast<double>(valid) >=
         kMinTrackedFractionWithClipBackground * static_cast<double>(tracked.size());
}

using ProgressFn = void (*)(void* ctx, std::int64_t done, std::int64_t total);

// Every frame through the tracking, once, with the background already decided.
Result<std::vector<TrackedFrame>> track_every_frame(const AnalyzeOptions& options,
                                                    AnalysisInputs& in, FrameTracking& tracking,
                                                    ProgressFn progress, void* progress_ctx) {
  std::vector<TrackedFrame> tracked;
  if (in.info.frame_count > 0) tracked.reserve(static_cast<std::size_t>(in.info.frame_count));
  Frame frame;
  for (;;) {
    const Status s = in.source->next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    if (!s) return s;
    STRIDECAM_RETURN_IF_ERROR(tracking.process(frame.yuv(), tracked));
    if (progress)
      progress(progress_ctx, static_cast<std::int64_t>(tracked.size()), in.info.frame_count);
  }
  if (tracked.empty()) {
    return Status::error(StatusCode::kDataLoss, "video '%s' holds no frames",
                         options.video_path.c_str());
  }
  if (!tracking.learned_background()) {
    return Status::error(StatusCode::kFailedPrecondition,
                         "the video ends before the empty background was learned (%lld frames)",
                         static_cast<long long>(tracked.size()));
  }
  STRIDECAM_RETURN_IF_ERROR(tracking.finish(tracked));
  return tracked;
}

// The frames tracked against the background decided: the lead-in's (or the
// --background image) as they come, or, when `no_lead_in` says why the clip
// has none, one learned first from the whole clip; if that one does not
// track the runner either, `no_lead_in` is the answer (with its remedy,
// --background).
Result<std::vector<TrackedFrame>> track_video(const AnalyzeOptions& options, AnalysisInputs& in,
                                              FrameTracking& tracking, const Status& no_lead_in,
                                              ProgressFn progress, void* progress_ctx) {
  const bool from_clip = !no_lead_in.is_ok();
  if (from_clip) STRIDECAM_RETURN_IF_ERROR(learn_background_from_clip(options, tracking));
  auto tracked = track_every_frame(options, in, tracking, progress, progress_ctx);
  if (tracked && from_clip && !clip_background_tracks(*tracked)) return no_lead_in;
  return tracked;
}

// The mirrored model must fit this much better than the given facing's for
// --facing to count as contradicted: a single screening is noisy, and the
// automatic choice already rechecks calls closer than 20%.
constexpr float kFacingContradictionMargin = 0.3F;

const char* facing_name(Facing facing) {
  return facing == Facing::kRight ? "right" : "left";
}

// A sentence when the video contradicts --facing; empty otherwise.
std::string facing_contradiction(const FacingEvidence& e) {
  if (!e.contradicts_given(kFacingContradictionMargin)) return "";
  const Facing other = e.given == Facing::kRight ? Facing::kLeft : Facing::kRight;
  char text[320];
  std::snprintf(text, sizeof text,
                "--facing %s contradicts the video: a %s-facing body model fits the runner's "
                "outline with %.0f%% less mismatch, so the angles are likely mirrored; check "
                "--facing or leave it at auto",
                facing_name(e.given), facing_name(other),
                100.0 * (1.0 - e.mirrored_cost / e.given_cost));
  return text;
}

// The contract's files from the tracked frames.
Result<AnalysisReport> write_outputs(const AnalyzeOptions& options, AnalysisInputs& in,
                                     const FrameTracking& tracking,
                                     std::vector<TrackedFrame>& tracked) {
  AnalysisScene scene = scene_from_options(options, in.info.fps, in.info.width, in.info.height);
  if (in.calibration) {
    undistort_tracked_frames(*in.calibration, tracking.facing(), tracked);
    if (in.calibration->plane_px_per_m) scene.px_per_m = *in.calibration->plane_px_per_m;
  } else {
    // Measured in the distorted image: with a lens calibration the
    // undistorted feet give the belt's slope instead.
    scene.scene_slope = tracking.scene_belt_slope();
  }
  std::vector<std::string> warnings;
  if (std::string facing = facing_contradiction(tracking.facing_evidence()); !facing.empty())
    warnings.push_back(std::move(facing));
  auto gait = write_gait_outputs(
      tracked, scene, in.out.staging_path(),
      {options.video_path, options.fps_override, in.overlay_path, in.calibration}, warnings);
  if (!gait) return gait.status();
  STRIDECAM_RETURN_IF_ERROR(write_model_file(in.out.staging_path(), tracking.model_text()));
  STRIDECAM_RETURN_IF_ERROR(in.out.commit());
  AnalysisReport report;
  report.fps = in.info.fps;
  report.frames = static_cast<std::int64_t>(tracked.size());
  report.valid_frames = gait->valid_frames;
  report.strides = gait->strides;
  report.steps = gait->steps;
  report.warnings = std::move(warnings);
  return report;
}

}  // namespace

Result<AnalysisReport> run_analysis(const AnalyzeOptions& options, ProgressFn progress,
                                    void* progress_ctx) {
  AnalysisInputs in;
  FrameTracking tracking;
  STRIDECAM_RETURN_IF_ERROR(open_inputs(options, in, tracking));
  // Decided first: --background IMAGE, else the clip's empty lead-in, else
  // (no empty treadmill at the start) frames from across the whole clip.
  Status no_lead_in = Status::ok();
  if (options.background_path.empty()) {
    no_lead_in = find_empty_lead_in(options, in.info);
    if (!no_lead_in && no_lead_in.code() != StatusCode::kFailedPrecondition) return no_lead_in;
  }
  auto tracked = track_video(options, in, tracking, no_lead_in, progress, progress_ctx);
  if (!tracked) return tracked.status();
  auto report = write_outputs(options, in, tracking, *tracked);
  if (report) report->background_from_clip = !no_lead_in.is_ok();
  return report;
}

}  // namespace stridecam
