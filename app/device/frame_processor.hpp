// Per-frame processing as the device pipeline sees it: segmentation, body
// model generation and tracking behind one interface (TrackingProcessor on
// the device; tests also use a cheap stand-in). configure()
// sizes every buffer once; process() then neither allocates nor throws, and
// fills a fixed-size result. The processor decides when the background is
// learned and when the model is ready, through the phase it reports.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "algo/body/body_angles.hpp"
#include "algo/body/body_model.hpp"
#include "algo/core/status.hpp"
#include "drivers/camera/frame_source.hpp"

namespace stridecam::device {

enum class ProcessingPhase : std::uint8_t { kLearningBackground, kGeneratingModel, kTracking };

struct FrameResult {
  std::uint64_t sequence = 0;     // the camera's frame number
  std::int64_t timestamp_ns = 0;  // sensor time
  ProcessingPhase phase = ProcessingPhase::kLearningBackground;
  bool valid = false;  // angles and joints mean something only when true
  SegmentAngles angles;
  // The body model's landmarks (by Landmark), anatomical sides, input pixels.
  std::array<Point2f, kLandmarkCount> joints_px{};
  float fit = 0;                    // the tracker's fit quality in [0, 1] when valid
  Side near_side = kRight;          // the leg toward the camera (the tracker's facing)
  std::uint32_t foreground_px = 0;  // silhouette size, for status and diagnostics
  // The belt's slope in the image (dy/dx) from the empty scene's lines, once
  // the background is learnt (Segmenter::scene_belt_slope): the camera's roll.
  std::optional<float> scene_slope;
};

class FrameProcessor {
 public:
  virtual ~FrameProcessor() = default;
  // Once, at start-up, with the camera's frame size.
  virtual Status configure(int width, int height) = 0;
  // Forgets the last session's background and model (no allocation).
  virtual void begin_session() = 0;
  virtual void process(const Frame& frame, FrameResult& result) = 0;
  // The body model as text for the session record, once the phase is
  // kTracking; returns the bytes written into `out` (0: nothing to store).
  virtual std::size_t describe_model(std::span<char> out) const = 0;
};

}  // namespace stridecam::device
