// The device's FrameProcessor: the real segmenter and tracker (configured by
// TrackingStages exactly as `stridecam analyze` configures them), reporting
//
//   kLearningBackground  while the segmenter learns the empty treadmill
//                        (someone in view while learning: it starts again)
//   kGeneratingModel     background learned, no body model yet
//   kTracking            the tracker has a model
//
// Live mode cannot relabel the past as the offline pipeline does: until the
// tracker has decided which leg is the near one (TrackingStep::sides_decided)
// a pose's left/right labels are a guess, so those frames are reported
// valid = false; from then on every tracked frame is valid with anatomical
// sides. configure() sizes everything; process() neither allocates nor throws.
#pragma once

#include "algo/pipeline/tracking_stages.hpp"
#include "algo/track/tracker_config.hpp"
#include "app/device/frame_processor.hpp"

namespace stridecam::device {

struct TrackingProcessorSettings {
  double fps = 120.0;
  int background_frames = 0;  // 0: the segmenter's default learning time
  FacingChoice facing = FacingChoice::kAuto;
  float subject_height_m = 0;  // 0: not given
};

class TrackingProcessor final : public FrameProcessor {
 public:
  explicit TrackingProcessor(const TrackingProcessorSettings& settings) : settings_(settings) {}

  Status configure(int width, int height) override;
  void begin_session() override;
  void process(const Frame& frame, FrameResult& result) override;
  std::size_t describe_model(std::span<char> out) const override;

  // Frames tracked before the near leg was known (reported invalid).
  std::uint64_t frames_before_sides_decided() const { return undecided_frames_; }

 private:
  ProcessingPhase phase_of(const TrackingStep& step) const;

  TrackingProcessorSettings settings_;
  TrackingStages stages_;
  int width_ = 0, height_ = 0;
  bool configured_ = false;
  std::uint64_t undecided_frames_ = 0;
  ProcessingPhase phase_ = ProcessingPhase::kLearningBackground;
};

}  // namespace stridecam::device
