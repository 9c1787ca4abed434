// The per-frame tracking that `stridecam analyze` (FrameTracking) and the
// device (TrackingProcessor) both run, configured in one place: segmentation
// at the processing size, then registration of the body model once the
// background is learned; the pose's stance feet go back to the segmenter
// (StanceFootKeepOut). The landmarks come out with anatomical sides, in
// input pixels. configure() sizes everything; process() never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "algo/body/body_model.hpp"
#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/pipeline/stance_foot_keep_out.hpp"
#include "algo/segment/segmenter.hpp"
#include "algo/track/tracker.hpp"

namespace stridecam {

struct TrackingSetup {
  double fps = 0;
  FacingChoice facing = FacingChoice::kAuto;
  float subject_height_m = 0;  // 0: not given (the generation silhouette's height sets the scale)
  int learning_frames = 0;     // 0: the segmenter's default learning time
  std::uint64_t tracker_seed = TrackerConfig{}.seed;  // the particle swarm's random sequence
};

// The body model's landmarks, indexed by Landmark, anatomical sides.
using AnatomicalLandmarks = std::array<Point2f, kLandmarkCount>;

struct TrackingStep {
  SegmentationPhase phase = SegmentationPhase::kUnconfigured;
  int runner_area_px = 0;
  // Null unless the frame was registered with a valid pose; valid until the
  // next process() call.
  const PoseEstimate* pose = nullptr;
  // Whether the near leg is known: a pose since configure()/restart() said so
  // (PoseEstimate::sides_decided, latched). Before, a pose's left/right
  // labels are a guess: the device reports such frames invalid, analyze
  // relabels them once the sides are known.
  bool sides_decided = false;
};

class TrackingStages {
 public:
  Status configure(const TrackingSetup& setup, int width_px, int height_px);
  // A new session: learn the background again and forget the model.
  void restart();
  // An empty-treadmill image at the input size, for clips without empty frames.
  Status set_background(ConstYuvView frame);
  Status set_background(ConstGrayView luma) { return set_background(ConstYuvView(luma)); }
  // Or frames from across a clip that shows the runner passing by from its
  // start (Segmenter::add_background_sample), then set_background_from_samples().
  Status add_background_sample(ConstYuvView frame);
  Status add_background_sample(ConstGrayView luma) {
    return add_background_sample(ConstYuvView(luma));
  }
  Status set_background_from_samples();
  // Errors: those of Segmenter::process (wrong size, no empty background).
  Result<TrackingStep> process(ConstYuvView frame);
  Result<TrackingStep> process(ConstGrayView luma) { return process(ConstYuvView(luma)); }

  const Segmenter& segmenter() const { return *segmenter_; }
  const Tracker& tracker() const { return *tracker_; }
  // Input pixels per processing pixel (the landmarks' scale).
  float scale() const { return scale_; }
  // The model in the documented text format; 0 characters before one exists.
  Result<std::size_t> format_model(std::span<char> out) const;

 private:
  std::unique_ptr<Segmenter> segmenter_;
  std::unique_ptr<Tracker> tracker_;
  float scale_ = 1;
  PoseEstimate pose_;
  bool sides_decided_ = false;
  StanceFootKeepOut stance_feet_;
};

// The pose's landmarks with the model's leg chains mapped to anatomical sides
// (PoseEstimate::right_is_model_right), multiplied by `scale`.
AnatomicalLandmarks anatomical_landmarks(const PoseEstimate& pose, float scale);
// Right and left landmarks exchanged (relabelling a frame output on a guess).
void swap_landmark_sides(AnatomicalLandmarks& landmarks);

}  // namespace stridecam
