// Our segmenter and OpenCV's MOG2 on the same frames: MOG2 gets exactly the
// luma our segmenter reduced to the processing size (the learning frames
// included), with its default parameters otherwise.
#pragma once

#include <cstdint>
#include <cstdio>
#include <vector>

#include <opencv2/video/background_segm.hpp>

#include "algo/segment/segmenter.hpp"
#include "tests/bench/mask_scores.hpp"

namespace stridecam::bench {

// Per-frame results of one step, for whoever accumulates them.
struct StepResult {
  bool scored = false;  // ours was tracking before this frame
  double ours_ns = 0.0;
  double mog2_ns = 0.0;
  std::uint64_t allocations = 0;  // made by our segmenter during this frame
  double ours_foreground_fraction = 0.0;
  double mog2_foreground_fraction = 0.0;
};

class SideBySide {
 public:
  SideBySide() = default;
  SideBySide(const SideBySide&) = delete;
  SideBySide& operator=(const SideBySide&) = delete;
  ~SideBySide() {
    if (masks_file_) std::fclose(masks_file_);
  }
  Status configure(const SegmenterConfig& config, int width, int height);
  // One frame through both. Scores into ours/mog2 when the frame has truth
  // and our segmenter is past learning.
  // `shadow` (may be empty): the truth of the runner's cast shadow.
  Result<StepResult> step(ConstYuvView frame, ConstGrayView truth, ConstGrayView shadow,
                          MaskScores* ours, MaskScores* mog2);
  Segmenter& segmenter() { return segmenter_; }
  // MOG2 alone on what our segmenter saw: its reduced luma and, when the
  // frame had colour, its reduced chroma (MOG2 then models Y, U, V).
  void feed_mog2(ConstGrayView luma, ConstGrayView u = {}, ConstGrayView v = {});
  // MOG2 on an image already prepared (1 or 3 channels at the processing size).
  void apply_mog2(const cv::Mat& image) { mog2_->apply(image, mog2_foreground_); }

 private:
  Segmenter segmenter_;
  cv::Ptr<cv::BackgroundSubtractorMOG2> mog2_;
  cv::Mat mog2_foreground_;
  LumaDownsampler truth_downsampler_;
  std::vector<std::uint8_t> small_truth_, small_shadow_;
  cv::Mat mog2_input_;
  int width_ = 0, height_ = 0;
  std::FILE* masks_file_ = nullptr;  // STRIDECAM_BENCH_MASKS
};

// MOG2's foreground value; its shadows (127) are background here.
inline constexpr std::uint8_t kMog2Foreground = 255;

}  // namespace stridecam::bench
