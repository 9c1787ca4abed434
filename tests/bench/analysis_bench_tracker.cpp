#include "tests/bench/analysis_bench_tracker.hpp"

#include "app/analyze/frame_tracking.hpp"
#include "drivers/camera/y4m_file_source.hpp"
#include "tests/bench/tracking_bench_io.hpp"

namespace stridecam::bench {

// The same per-frame pipeline as `stridecam analyze` (FrameTracking), fed from
// the clip's y4m.
Result<TrackedClip> track_clip(const std::filesystem::path& dir, double fps, int width, int height,
                               std::uint64_t tracker_seed) {
  auto video = Y4mFileSource::open((dir / "video.y4m").string());
  if (!video) return video.status();
  FrameTracking tracking;
  STRIDECAM_RETURN_IF_ERROR(tracking.configure(AnalyzeOptions{}, width, height, fps, tracker_seed));
  TrackedClip out;
  ConstYuvView frame;
  while (tracking::next_frame(*video.value(), &frame))
    STRIDECAM_RETURN_IF_ERROR(tracking.process(frame, out.frames));
  STRIDECAM_RETURN_IF_ERROR(tracking.finish(out.frames));
  out.facing = tracking.facing();
  out.belt_slope = tracking.scene_belt_slope();
  return out;
}

}  // namespace stridecam::bench
