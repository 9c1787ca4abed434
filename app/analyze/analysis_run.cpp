#include "app/analyze/analysis_run.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "app/analyze/frame_tracking.hpp"
#include "app/analyze/gait_outputs.hpp"
#include "algo/pipeline/tracked_undistortion.hpp"
#include "app/calibrate/camera_calibration.hpp"
#include "drivers/camera/open_video.hpp"
#include "drivers/storage/atomic_file.hpp"
#if defined(STRIDECAM_OFFLINE_TOOLS)
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace stridecam {
namespace {

// --background: an empty-treadmill picture at the video's size (host builds).
Status load_background(const std::string& path, const VideoInfo& video, FrameTracking& tracking) {
#if defined(STRIDECAM_OFFLINE_TOOLS)
  cv::Mat gray;
  try {
    gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    gray.release();
  }
  if (gray.empty()) {
    return Status::error(StatusCode::kDataLoss, "background image '%s' cannot be read",
                         path.c_str());
  }
  if (gray.cols != video.width || gray.rows != video.height) {
    return Status::error(StatusCode::kInvalidArgument,
                         "background image '%s' is %dx%d but the video is %dx%d", path.c_str(),
                         gray.cols, gray.rows, video.width, video.height);
  }
  return tracking.set_background({gray.ptr<const std::uint8_t>(0), gray.cols, gray.rows,
                                  static_cast<std::ptrdiff_t>(gray.step[0])});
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
    STRIDECAM_RETURN_IF_ERROR(tracking.add_background_sample(frame.luma));
  }
  return tracking.set_background_from_samples();
}

Status write_model_file(const std::string& dir, const std::string& text) {
  if (text.empty()) return Status::ok();
  AtomicFile file;
  STRIDECAM_RETURN_IF_ERROR(file.open(dir, "body_model.txt"));
  STRIDECAM_RETURN_IF_ERROR(file.write(text));
  return file.commit();
}

}  // namespace

namespace {

Result<AnalysisReport> analyse_once(const AnalyzeOptions& options, bool background_from_clip,
                                    void (*progress)(void* ctx, std::int64_t done,
                                                     std::int64_t total),
                                    void* progress_ctx) {
  // Output first: a run that cannot write should fail before minutes of work.
  STRIDECAM_RETURN_IF_ERROR(prepare_output_directory(options.out_dir));
  std::optional<CameraCalibration> calibration;
  if (!options.calibration_path.empty()) {
    auto loaded = load_calibration(options.calibration_path);
    if (!loaded) return loaded.status();
    calibration = *loaded;
  }
  auto opened = open_video(options.video_path, options.fps_override);
  if (!opened) return opened.status();
  FrameSource& source = *opened.value();
  const VideoInfo info = source.info();

  FrameTracking tracking;
  STRIDECAM_RETURN_IF_ERROR(tracking.configure(options, info.width, info.height, info.fps));
  if (!options.background_path.empty()) {
    STRIDECAM_RETURN_IF_ERROR(load_background(options.background_path, info, tracking));
  } else if (background_from_clip) {
    STRIDECAM_RETURN_IF_ERROR(learn_background_from_clip(options, tracking));
  }
  if (calibration)
    STRIDECAM_RETURN_IF_ERROR(check_calibration_fits(*calibration, info.width, info.height));

  AnalysisReport report;
  report.fps = info.fps;
  std::vector<TrackedFrame> tracked;
  if (info.frame_count > 0) tracked.reserve(static_cast<std::size_t>(info.frame_count));
  Frame frame;
  for (;;) {
    const Status s = source.next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    if (!s) return s;
    STRIDECAM_RETURN_IF_ERROR(tracking.process(frame.luma, tracked));
    ++report.frames;
    if (progress) progress(progress_ctx, report.frames, info.frame_count);
  }
  if (report.frames == 0) {
    return Status::error(StatusCode::kDataLoss, "video '%s' holds no frames",
                         options.video_path.c_str());
  }
  if (!tracking.learned_background()) {
    return Status::error(StatusCode::kFailedPrecondition,
                         "the video ends before the empty background was learned (%lld frames)",
                         static_cast<long long>(report.frames));
  }
  if (background_from_clip) {
    // A runner who stays on the same pixels (a treadmill) is part of the
    // clip's median: then almost nothing is tracked, and the remedy is an
    // empty-treadmill image, not a verdict on the runner.
    const auto valid = std::count_if(tracked.begin(), tracked.end(),
                                     [](const TrackedFrame& t) { return t.valid; });
    if (static_cast<double>(valid) <
        kMinTrackedFractionWithClipBackground * static_cast<double>(report.frames)) {
      return Status::error(StatusCode::kFailedPrecondition,
                           "a background from the whole clip tracks the runner in only %lld of "
                           "%lld frames",
                           static_cast<long long>(valid), static_cast<long long>(report.frames));
    }
  }

  AnalysisScene scene = scene_from_options(options, info.fps, info.width, info.height);
  if (calibration) {
    undistort_tracked_frames(*calibration, tracking.facing(), tracked);
    if (calibration->plane_px_per_m) scene.px_per_m = *calibration->plane_px_per_m;
  }
  auto gait = write_gait_outputs(
      tracked, scene, options.out_dir,
      {options.video_path, options.fps_override, options.overlay_path, calibration});
  if (!gait) return gait.status();
  STRIDECAM_RETURN_IF_ERROR(write_model_file(options.out_dir, tracking.model_text()));
  report.valid_frames = gait->valid_frames;
  report.strides = gait->strides;
  report.steps = gait->steps;
  return report;
}

}  // namespace

Result<AnalysisReport> run_analysis(const AnalyzeOptions& options,
                                    void (*progress)(void* ctx, std::int64_t done,
                                                     std::int64_t total),
                                    void* progress_ctx) {
  auto first = analyse_once(options, false, progress, progress_ctx);
  if (first || first.status().code() != StatusCode::kFailedPrecondition ||
      !options.background_path.empty()) {
    return first;
  }
  // No empty treadmill at the start: learn the background from the whole clip.
  auto second = analyse_once(options, true, progress, progress_ctx);
  if (!second && second.status().code() == StatusCode::kFailedPrecondition) return first;
  if (second) second->background_from_clip = true;
  return second;
}

}  // namespace stridecam
