#include "app/device/tracking_processor.hpp"

#include <algorithm>

namespace stridecam::device {

Status TrackingProcessor::configure(int width, int height) {
  if (width <= 0 || height <= 0 || !(settings_.fps > 0) || settings_.background_frames < 0) {
    return Status::error(StatusCode::kInvalidArgument, "bad processor configuration");
  }
  TrackingSetup setup;
  setup.fps = settings_.fps;
  setup.facing = settings_.facing;
  setup.subject_height_m = settings_.subject_height_m;
  setup.learning_frames = settings_.background_frames;
  STRIDECAM_RETURN_IF_ERROR(stages_.configure(setup, width, height));
  width_ = width;
  height_ = height;
  configured_ = true;
  begin_session();
  return Status::ok();
}

void TrackingProcessor::begin_session() {
  if (!configured_) return;
  stages_.restart();
  undecided_frames_ = 0;
  phase_ = ProcessingPhase::kLearningBackground;
}

ProcessingPhase TrackingProcessor::phase_of(const TrackingStep& step) const {
  if (step.phase != SegmentationPhase::kTracking) return ProcessingPhase::kLearningBackground;
  return stages_.tracker().has_model() ? ProcessingPhase::kTracking
                                       : ProcessingPhase::kGeneratingModel;
}

void TrackingProcessor::process(const Frame& frame, FrameResult& result) {
  result = FrameResult{};
  result.sequence = frame.sequence;
  result.timestamp_ns = frame.timestamp_ns;
  result.phase = phase_;
  if (!configured_ || !frame.luma.same_size(width_, height_)) return;  // reported invalid
  Result<TrackingStep> step = stages_.process(frame.yuv());
  if (!step) {
    // The only error of a right-sized frame: someone was in view while the
    // background was learned. Learn again; the LED still says "keep it empty".
    if (stages_.segmenter().phase() == SegmentationPhase::kNoEmptyBackground) stages_.restart();
    phase_ = result.phase = ProcessingPhase::kLearningBackground;
    return;
  }
  phase_ = result.phase = phase_of(step.value());
  result.scene_slope = stages_.segmenter().scene_belt_slope();
  result.foreground_px = static_cast<std::uint32_t>(std::max(0, step->runner_area_px));
  const PoseEstimate* pose = step->pose;
  if (pose == nullptr) return;
  if (!step->sides_decided) {
    ++undecided_frames_;
    return;
  }
  result.valid = true;
  result.angles = pose->angles;
  result.fit = pose->fit;
  result.near_side = stages_.tracker().facing() == Facing::kRight ? kRight : kLeft;
  result.joints_px = anatomical_landmarks(*pose, stages_.scale());
}

std::size_t TrackingProcessor::describe_model(std::span<char> out) const {
  if (phase_ != ProcessingPhase::kTracking || out.empty()) return 0;
  Result<std::size_t> n = stages_.format_model(out);
  return n ? std::min(n.value(), out.size()) : 0;
}

}  // namespace stridecam::device
