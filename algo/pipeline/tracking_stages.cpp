#include "algo/pipeline/tracking_stages.hpp"

#include <utility>

#include "algo/body/model_text_format.hpp"

namespace stridecam {

Status TrackingStages::configure(const TrackingSetup& setup, int width_px, int height_px) {
  segmenter_ = std::make_unique<Segmenter>();
  tracker_ = std::make_unique<Tracker>();
  SegmenterConfig sc;
  sc.frame_rate_hz = static_cast<float>(setup.fps);
  sc.learning_frames = setup.learning_frames;
  STRIDECAM_RETURN_IF_ERROR(segmenter_->configure(sc, width_px, height_px));
  TrackerConfig tc;
  tc.width_px = segmenter_->processing_width();
  tc.height_px = segmenter_->processing_height();
  tc.fps = static_cast<float>(setup.fps);
  tc.facing = setup.facing;
  tc.subject_height_m = setup.subject_height_m;
  tc.seed = setup.tracker_seed;
  STRIDECAM_RETURN_IF_ERROR(tracker_->configure(tc));
  scale_ = static_cast<float>(width_px) / static_cast<float>(tc.width_px);
  sides_decided_ = false;
  stance_feet_.reset();
  return Status::ok();
}

void TrackingStages::restart() {
  segmenter_->restart_learning();
  tracker_->reset();
  sides_decided_ = false;
  stance_feet_.reset();
}

Status TrackingStages::set_background(ConstYuvView frame) {
  return segmenter_->set_background(frame);
}

Status TrackingStages::add_background_sample(ConstYuvView frame) {
  return segmenter_->add_background_sample(frame);
}

Status TrackingStages::set_background_from_samples() {
  return segmenter_->set_background_from_samples();
}

Result<TrackingStep> TrackingStages::process(ConstYuvView frame) {
  Result<SegmentationFrame> seg = segmenter_->process(frame);
  if (!seg) return seg.status();
  TrackingStep step;
  step.phase = seg->phase;
  step.runner_area_px = seg->runner_area_px;
  step.sides_decided = sides_decided_;
  if (seg->phase != SegmentationPhase::kTracking) return step;
  Result<PoseEstimate> pose = tracker_->track({seg->silhouette, seg->luma, seg->silhouette_bits});
  const bool posed = pose && pose->valid;
  stance_feet_.update(posed ? &pose.value() : nullptr, tracker_->model(), *segmenter_);
  if (!posed) return step;
  pose_ = pose.value();
  step.pose = &pose_;
  sides_decided_ = sides_decided_ || pose_.sides_decided;
  step.sides_decided = sides_decided_;
  return step;
}

Result<std::size_t> TrackingStages::format_model(std::span<char> out) const {
  if (!tracker_ || !tracker_->has_model()) return std::size_t{0};
  return format_body_model(tracker_->model(), out);
}

AnatomicalLandmarks anatomical_landmarks(const PoseEstimate& pose, float scale) {
  AnatomicalLandmarks out{};
  for (int i = 0; i < kLandmarkCount; ++i) {
    // Left/right pairs sit side by side from the hips down.
    const int anatomical =
        (!pose.right_is_model_right && i >= index_of(Landmark::kRightHip)) ? (i ^ 1) : i;
    const Point2f& p = pose.landmarks[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(anatomical)] = {p.x * scale, p.y * scale};
  }
  return out;
}

void swap_landmark_sides(AnatomicalLandmarks& landmarks) {
  for (int i = index_of(Landmark::kRightHip); i + 1 < kLandmarkCount; i += 2)
    std::swap(landmarks[static_cast<std::size_t>(i)], landmarks[static_cast<std::size_t>(i + 1)]);
}

}  // namespace stridecam
