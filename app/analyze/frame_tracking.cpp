#include "app/analyze/frame_tracking.hpp"

#include "algo/body/model_text_format.hpp"
#include "algo/track/contract_angles.hpp"

namespace stridecam {
namespace {

// The model's chains become anatomical sides; left/right pairs sit side by side.
TrackedFrame tracked_from(const PoseEstimate& pose, float scale) {
  TrackedFrame t;
  t.valid = true;
  t.angles = pose.angles;
  for (int i = 0; i < kLandmarkCount; ++i) {
    const int anatomical =
        (!pose.right_is_model_right && i >= index_of(Landmark::kRightHip)) ? (i ^ 1) : i;
    t.joints_px[static_cast<std::size_t>(anatomical)] = {
        pose.landmarks[static_cast<std::size_t>(i)].x * scale,
        pose.landmarks[static_cast<std::size_t>(i)].y * scale};
  }
  return t;
}

void swap_sides(TrackedFrame& t) {
  t.angles = with_sides_swapped(t.angles);
  for (int i = index_of(Landmark::kRightHip); i + 1 < kJointCount; i += 2) {
    std::swap(t.joints_px[static_cast<std::size_t>(i)],
              t.joints_px[static_cast<std::size_t>(i + 1)]);
  }
}

}  // namespace

Status FrameTracking::configure(const AnalyzeOptions& options, int width_px, int height_px,
                                double fps) {
  segmenter_ = std::make_unique<Segmenter>();
  tracker_ = std::make_unique<Tracker>();
  SegmenterConfig sc;
  sc.frame_rate_hz = static_cast<float>(fps);
  STRIDECAM_RETURN_IF_ERROR(segmenter_->configure(sc, width_px, height_px));
  TrackerConfig tc;
  tc.width_px = segmenter_->processing_width();
  tc.height_px = segmenter_->processing_height();
  tc.fps = static_cast<float>(fps);
  tc.facing = options.facing == FacingOption::kLeft    ? FacingChoice::kLeft
              : options.facing == FacingOption::kRight ? FacingChoice::kRight
                                                       : FacingChoice::kAuto;
  if (options.subject_height_m) tc.subject_height_m = static_cast<float>(*options.subject_height_m);
  STRIDECAM_RETURN_IF_ERROR(tracker_->configure(tc));
  scale_ = static_cast<float>(width_px) / static_cast<float>(tc.width_px);
  return Status::ok();
}

Status FrameTracking::set_background(ConstGrayView luma) {
  return segmenter_->set_background(luma);
}

bool FrameTracking::learned_background() const {
  return segmenter_->phase() == SegmentationPhase::kTracking;
}

Status FrameTracking::process(ConstGrayView luma, std::vector<TrackedFrame>& out) {
  Result<SegmentationFrame> seg = segmenter_->process(luma);
  if (!seg) {
    if (segmenter_->phase() == SegmentationPhase::kNoEmptyBackground) {
      return Status::error(StatusCode::kFailedPrecondition,
                           "the runner is in view from the first frame, so no empty background "
                           "can be learned: give an empty-treadmill image with --background IMAGE");
    }
    return seg.status();
  }
  out.emplace_back();
  if (seg->phase != SegmentationPhase::kTracking) return Status::ok();
  Result<PoseEstimate> pose = tracker_->track({seg->silhouette, seg->luma, seg->silhouette_bits});
  if (!pose || !pose->valid) return Status::ok();
  out.back() = tracked_from(*pose, scale_);
  if (sides_decided_) return Status::ok();
  if (!pose->sides_decided) {
    if (provisional_right_is_model_right_.empty()) provisional_begin_ = out.size() - 1;
    provisional_right_is_model_right_.resize(out.size() - provisional_begin_);
    provisional_right_is_model_right_.back() = pose->right_is_model_right;
    return Status::ok();
  }
  // The near leg is known now: relabel what was output on a guess.
  sides_decided_ = true;
  for (std::size_t i = 0; i < provisional_right_is_model_right_.size(); ++i) {
    TrackedFrame& t = out[provisional_begin_ + i];
    if (t.valid && provisional_right_is_model_right_[i] != pose->right_is_model_right)
      swap_sides(t);
  }
  provisional_right_is_model_right_.clear();
  return Status::ok();
}

std::string FrameTracking::model_text() const {
  if (!tracker_ || !tracker_->has_model()) return {};
  std::string text(kBodyModelTextCapacity, '\0');
  auto n = format_body_model(tracker_->model(), {text.data(), text.size()});
  if (!n) return {};
  text.resize(*n);
  return text;
}

}  // namespace stridecam
