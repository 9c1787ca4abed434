// The per-frame half of the offline pipeline: segmentation then registration,
// turned into TrackedFrames with anatomical sides and input-resolution pixels.
// Once every frame is in, finish() labels the legs over the whole clip
// (label_near_chains): the tracker's own labels are the live ones, decided
// frame by frame. Then the far leg's angles are repaired from the near leg
// half a stride away where they stray (far_leg_repair.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/gait/tracked_frame.hpp"
#include "algo/pipeline/tracking_stages.hpp"
#include "algo/track/leg_labelling.hpp"
#include "algo/track/tracker_config.hpp"
#include "app/analyze/analyze_options.hpp"

namespace stridecam {

class FrameTracking {
 public:
  // tracker_seed: the swarm's random sequence (benchmarks vary it; analyze keeps the default).
  Status configure(const AnalyzeOptions& options, int width_px, int height_px, double fps,
                   std::uint64_t tracker_seed = TrackerConfig{}.seed);
  // An empty-treadmill image at the input size, for clips without empty frames.
  Status set_background(ConstYuvView frame);
  // Or frames from across the clip (TrackingStages::add_background_sample).
  Status add_background_sample(ConstYuvView frame);
  Status set_background_from_samples();
  // Appends one TrackedFrame for `frame` to `out` (invalid when untracked).
  Status process(ConstYuvView frame, std::vector<TrackedFrame>& out);
  // After the last frame: relabels `out` (every frame process() appended)
  // with the legs as the whole clip decides them.
  Status finish(std::vector<TrackedFrame>& out);

  bool learned_background() const;
  // The model used, in the documented text format (empty before one exists).
  std::string model_text() const;
  // Which way the tracked runner faces (meaningful once a frame was tracked).
  Facing facing() const { return stages_.tracker().facing(); }
  // The belt's slope from the empty scene (Segmenter::scene_belt_slope).
  std::optional<double> scene_belt_slope() const {
    const std::optional<float> s = stages_.segmenter().scene_belt_slope();
    return s ? std::optional<double>(*s) : std::nullopt;
  }
  // With --facing given: how its model and the mirrored one fitted the runner.
  const FacingEvidence& facing_evidence() const { return stages_.tracker().facing_evidence(); }

 private:
  // Fewer still frames than this before motion: the runner was in view.
  static constexpr int kMinStillFramesForShortLeadIn = 3;
  Status no_empty_background() const;
  Status repair_far_leg_of(std::vector<TrackedFrame>& out) const;

  TrackingStages stages_;
  double fps_ = 0;
  bool fps_given_ = false;
  std::vector<LegLabelFrame> leg_frames_;  // one per frame appended to `out`
};

}  // namespace stridecam
