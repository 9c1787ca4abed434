#include "app/analyze/frame_tracking.hpp"

#include <algorithm>

#include "algo/body/model_text_format.hpp"
#include "algo/gait/far_leg_pose.hpp"
#include "algo/gait/far_leg_repair.hpp"
#include "algo/track/contract_angles.hpp"

namespace stridecam {
namespace {

TrackedFrame tracked_from(const PoseEstimate& pose, float scale) {
  TrackedFrame t;
  t.valid = true;
  t.angles = pose.angles;
  t.fit = pose.fit;
  t.joints_px = anatomical_landmarks(pose, scale);
  return t;
}

void swap_sides(TrackedFrame& t) {
  t.angles = with_sides_swapped(t.angles);
  swap_landmark_sides(t.joints_px);
}

}  // namespace

Status FrameTracking::configure(const AnalyzeOptions& options, int width_px, int height_px,
                                double fps, std::uint64_t tracker_seed) {
  fps_ = fps;
  fps_given_ = options.fps_override > 0;
  TrackingSetup setup;
  setup.fps = fps;
  setup.tracker_seed = tracker_seed;
  setup.facing = options.facing;
  if (options.subject_height_m)
    setup.subject_height_m = static_cast<float>(*options.subject_height_m);
  return stages_.configure(setup, width_px, height_px);
}

Status FrameTracking::set_background(ConstYuvView frame) {
  return stages_.set_background(frame);
}

Status FrameTracking::add_background_sample(ConstYuvView frame) {
  return stages_.add_background_sample(frame);
}

Status FrameTracking::set_background_from_samples() {
  return stages_.set_background_from_samples();
}

bool FrameTracking::learned_background() const {
  return stages_.segmenter().phase() == SegmentationPhase::kTracking;
}

Status FrameTracking::process(ConstYuvView frame, std::vector<TrackedFrame>& out) {
  Result<TrackingStep> step = stages_.process(frame);
  if (!step) {
    if (stages_.segmenter().phase() == SegmentationPhase::kNoEmptyBackground)
      return no_empty_background();
    return step.status();
  }
  out.emplace_back();
  const PoseEstimate* pose = step->pose;
  leg_frames_.push_back(pose != nullptr ? leg_label_frame_of(*pose) : LegLabelFrame{});
  if (pose != nullptr) out.back() = tracked_from(*pose, stages_.scale());
  return Status::ok();
}

Status FrameTracking::finish(std::vector<TrackedFrame>& out) {
  if (out.size() != leg_frames_.size()) {
    return Status::error(StatusCode::kInternal,
                         "leg labelling: %zu frames tracked but %zu given to relabel",
                         leg_frames_.size(), out.size());
  }
  std::vector<std::uint8_t> swap(out.size());
  STRIDECAM_RETURN_IF_ERROR(sides_to_swap(leg_frames_, LegLabellingConfig{}, swap));
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].valid && swap[i] != 0) swap_sides(out[i]);
  }
  return repair_far_leg_of(out);
}

// The far leg's angles where the tracker lost it, from the near leg half a
// stride away (far_leg_repair.hpp). Its landmarks stay as tracked.
Status FrameTracking::repair_far_leg_of(std::vector<TrackedFrame>& out) const {
  std::vector<SegmentAngles> angles(out.size());
  std::vector<std::uint8_t> valid(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    angles[i] = out[i].angles;
    valid[i] = out[i].valid ? 1 : 0;
  }
  const Side near = facing() == Facing::kRight ? kRight : kLeft;
  std::vector<std::uint8_t> changed(out.size());
  auto repaired = repair_far_leg(angles, valid, near, fps_, {}, changed);
  if (!repaired) return repaired.status();
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i].angles = angles[i];
  pose_far_leg(out, changed, near, facing());
  return Status::ok();
}

// What the learning saw: motion from the start (the runner in view), or a
// still lead-in that ended before the background's learning frames did
// (a short empty start, or an --fps that makes the learning span more frames).
Status FrameTracking::no_empty_background() const {
  const Segmenter& segmenter = stages_.segmenter();
  const int still = segmenter.still_frames_before_motion();
  const int needed = segmenter.learning_frames();
  if (still < std::max(kMinStillFramesForShortLeadIn, needed / 10)) {
    return Status::error(StatusCode::kFailedPrecondition,
                         "the runner is in view from the first frame, so no empty background "
                         "can be learned: give an empty-treadmill image with --background IMAGE");
  }
  return Status::error(StatusCode::kFailedPrecondition,
                       "the treadmill is empty for only %d frames, fewer than the %d (%.2g s at "
                       "%g fps) the background is learned from: %sgive an empty-treadmill image "
                       "with --background IMAGE",
                       still, needed, needed / fps_, fps_,
                       fps_given_ ? "check --fps, or " : "start with a longer empty lead-in, or ");
}

std::string FrameTracking::model_text() const {
  std::string text(kBodyModelTextCapacity, '\0');
  auto n = stages_.format_model({text.data(), text.size()});
  if (!n) return {};
  text.resize(*n);
  return text;
}

}  // namespace stridecam
