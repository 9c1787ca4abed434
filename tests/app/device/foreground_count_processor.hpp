// A cheap, deterministic FrameProcessor for the pipeline's own tests (threads,
// queues, faults, storage), which need the phases but not a runner: real but
// cheap work. (The device runs TrackingProcessor.)
// The first `background_frames` frames are averaged into a background; then
// it counts the pixels differing from it by more than a threshold, waits for a
// silhouette of at least `min_foreground_px` for `model_frames` frames in a
// row ("model generation"), and then "tracks" by counting. It never invents
// angles: every result has valid = false.
#pragma once

#include <cstdint>
#include <vector>

#include "app/device/frame_processor.hpp"

namespace stridecam::device::testing {

struct ForegroundCountSettings {
  int background_frames = 30;
  int difference_threshold = 25;  // grey levels
  std::uint32_t min_foreground_px = 200;
  int model_frames = 10;
};

class ForegroundCountProcessor final : public FrameProcessor {
 public:
  explicit ForegroundCountProcessor(const ForegroundCountSettings& settings = {})
      : settings_(settings) {}

  Status configure(int width, int height) override;
  void begin_session() override;
  void process(const Frame& frame, FrameResult& result) override;
  std::size_t describe_model(std::span<char> out) const override;

 private:
  std::uint32_t count_foreground(const Frame& frame) const;

  ForegroundCountSettings settings_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint16_t> sum_;  // background accumulator
  std::vector<std::uint8_t> background_;
  int frames_seen_ = 0;
  int model_streak_ = 0;
  ProcessingPhase phase_ = ProcessingPhase::kLearningBackground;
};

}  // namespace stridecam::device::testing
