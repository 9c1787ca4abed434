// The tracker's stance feet, handed back to the segmenter: a shoe on the belt
// that the silhouette misses would otherwise be sampled as encoder noise and
// raise its block's floor above itself, and stay missed
// (docs/design/segmentation.md, "A missed part raises its own floor"). Each
// foot whose ankle moved backwards since the last pose (a foot the belt
// carries) becomes a disc round that ankle, reaching a quarter beyond the
// model's heel and toe so it holds the foot at any angle the tracker got
// wrong, kept out of the next frame's noise samples. A swinging foot is not:
// the encoder's blotches trail it, and the floor must learn them there.
#pragma once

#include <array>

#include "algo/body/body_model.hpp"
#include "algo/segment/segmenter.hpp"
#include "algo/track/tracker.hpp"

namespace stridecam {

class StanceFootKeepOut {
 public:
  // The frame's pose (null: none, the discs are forgotten) into `segmenter`
  // for its next frame.
  void update(const PoseEstimate* pose, const BodyModel& model, Segmenter& segmenter);
  void reset() { have_previous_ = false; }

 private:
  std::array<float, 2> previous_ankle_x_{};  // model right, left chain
  bool have_previous_ = false;
};

}  // namespace stridecam
