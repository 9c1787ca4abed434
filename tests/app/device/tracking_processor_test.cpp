// The device's processor hands the whole frame, chroma included, to the
// tracking stages: their size check sees the chroma planes.
#include "app/device/tracking_processor.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stridecam::device {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr int kChromaWidth = kWidth / 2, kChromaHeight = kHeight / 2;
constexpr int kBackgroundFrames = 10;

// The phase after an empty treadmill was shown for long enough to be learned.
ProcessingPhase phase_after_empty_frames(ConstGrayView u, ConstGrayView v) {
  TrackingProcessorSettings settings;
  settings.background_frames = kBackgroundFrames;
  TrackingProcessor processor(settings);
  EXPECT_TRUE(processor.configure(kWidth, kHeight).is_ok());
  std::vector<std::uint8_t> luma(kWidth * kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      luma[y * kWidth + x] = static_cast<std::uint8_t>(40 + (x * 7 + y * 3) % 50);
  Frame frame;
  frame.luma = {luma.data(), kWidth, kHeight, kWidth};
  frame.u = u;
  frame.v = v;
  FrameResult result;
  for (int i = 0; i < 3 * kBackgroundFrames; ++i) {
    frame.sequence = static_cast<std::uint64_t>(i);
    frame.timestamp_ns = i * 8'333'333LL;
    processor.process(frame, result);
  }
  return result.phase;
}

TEST(TrackingProcessor, LearnsTheBackgroundFromColourFrames) {
  const std::vector<std::uint8_t> cb(kChromaWidth * kChromaHeight, 110),
      cr(kChromaWidth * kChromaHeight, 150);
  EXPECT_EQ(phase_after_empty_frames({cb.data(), kChromaWidth, kChromaHeight, kChromaWidth},
                                     {cr.data(), kChromaWidth, kChromaHeight, kChromaWidth}),
            ProcessingPhase::kGeneratingModel);
  EXPECT_EQ(phase_after_empty_frames({}, {}), ProcessingPhase::kGeneratingModel)
      << "luma-only frames as before";
}

TEST(TrackingProcessor, ChromaOfTheWrongSizeReachesTheStagesAndIsRefused) {
  // Full-size "chroma": the segmenter refuses every frame, so nothing is learned.
  const std::vector<std::uint8_t> wrong(kWidth * kHeight, 128);
  const ConstGrayView plane{wrong.data(), kWidth, kHeight, kWidth};
  EXPECT_EQ(phase_after_empty_frames(plane, plane), ProcessingPhase::kLearningBackground);
}

}  // namespace
}  // namespace stridecam::device
