// What the controller needs from a session pipeline; SessionPipeline is the
// real one, tests drive the controller with a synchronous fake.
#pragma once

#include <cstdint>

#include "app/device/frame_processor.hpp"
#include "app/device/session_sink.hpp"

namespace stridecam::device {

struct PipelineProgress {
  bool running = false;
  ProcessingPhase phase = ProcessingPhase::kLearningBackground;
  bool camera_lost = false;      // the camera failed or went away: finish the session
  bool failed = false;           // another error (wrong frame size): finish into safe state
  bool storage_gave_up = false;  // recording stopped (full disk); tracking goes on
  bool source_ended = false;     // a recorded video's every frame was processed
  std::uint64_t frames_captured = 0;
  std::uint64_t frames_processed = 0;
};

class SessionRunner {
 public:
  virtual ~SessionRunner() = default;
  virtual Status start_session() = 0;
  virtual PipelineProgress progress() const = 0;
  // The problem behind camera_lost / failed.
  virtual Status failure() const = 0;
  virtual SessionSummary finish_session(SessionEnd end) = 0;
  virtual void post_idle_event(const DeviceEvent& event) = 0;
};

}  // namespace stridecam::device
