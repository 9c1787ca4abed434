#include "tests/bench/analysis_bench_tracker.hpp"

#include <memory>

#include "algo/segment/segmenter.hpp"
#include "algo/track/tracker.hpp"
#include "tests/bench/tracking_bench_io.hpp"

namespace stridecam::bench {

static_assert(kJointCount == kLandmarkCount, "Joint mirrors algo/body's Landmark order");

Result<std::vector<TrackedFrame>> track_clip(const std::filesystem::path& dir, double fps,
                                             int width, int height) {
  tracking::Y4mLumaReader video;  // the tracking benchmark's reader
  STRIDECAM_RETURN_IF_ERROR(video.open(dir / "video.y4m"));
  auto segmenter = std::make_unique<Segmenter>();
  auto tracker = std::make_unique<Tracker>();
  SegmenterConfig sc;
  sc.frame_rate_hz = static_cast<float>(fps);
  sc.compute_distance = false;
  STRIDECAM_RETURN_IF_ERROR(segmenter->configure(sc, width, height));
  TrackerConfig tc;
  tc.width_px = segmenter->processing_width();
  tc.height_px = segmenter->processing_height();
  tc.fps = static_cast<float>(fps);
  STRIDECAM_RETURN_IF_ERROR(tracker->configure(tc));
  const float scale = static_cast<float>(width) / static_cast<float>(tc.width_px);
  std::vector<TrackedFrame> out;
  ConstGrayView luma;
  while (video.next(&luma)) {
    TrackedFrame t;
    Result<SegmentationFrame> seg = segmenter->process(luma);
    if (seg.is_ok() && seg->phase == SegmentationPhase::kTracking) {
      Result<PoseEstimate> pose = tracker->track({seg->silhouette, seg->luma});
      if (pose.is_ok() && pose->valid) {
        t.valid = true;
        t.angles = pose->angles;
        // Landmarks carry the model's labels; the model's right chain is the
        // anatomical right unless the resolver says otherwise.
        for (int i = 0; i < kLandmarkCount; ++i) {
          int anatomical = i;
          if (!pose->right_is_model_right && i >= index_of(Landmark::kRightHip))
            anatomical = i ^ 1;  // right/left pairs sit next to each other
          t.joints_px[static_cast<std::size_t>(anatomical)] = {
              pose->landmarks[static_cast<std::size_t>(i)].x * scale,
              pose->landmarks[static_cast<std::size_t>(i)].y * scale};
        }
      }
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace stridecam::bench
