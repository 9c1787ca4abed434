#include "tests/bench/analysis_bench_tracker.hpp"

#include "app/analyze/frame_tracking.hpp"
#include "tests/bench/tracking_bench_io.hpp"

namespace stridecam::bench {

// The same per-frame pipeline as `stridecam analyze` (FrameTracking), fed from
// the clip's y4m.
Result<TrackedClip> track_clip(const std::filesystem::path& dir, double fps, int width, int height,
                               std::uint64_t tracker_seed) {
  tracking::Y4mLumaReader video;  // the tracking benchmark's reader
  STRIDECAM_RETURN_IF_ERROR(video.open(dir / "video.y4m"));
  FrameTracking tracking;
  STRIDECAM_RETURN_IF_ERROR(tracking.configure(AnalyzeOptions{}, width, height, fps, tracker_seed));
  TrackedClip out;
  ConstGrayView luma;
  while (video.next(&luma))
    STRIDECAM_RETURN_IF_ERROR(tracking.process(luma, out.frames));
  out.facing = tracking.facing();
  return out;
}

}  // namespace stridecam::bench
