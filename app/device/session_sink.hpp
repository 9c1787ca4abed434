// What the pipeline hands to its consumers — the serial link (the protocol's
// LinkStreamer plugs in behind this) and the session recorder — each on its
// own thread, fed by its own bounded queue. A sink's calls must return in
// bounded time; a slow sink only fills its own queue, and its frames are then
// dropped and counted, never waited for. All types are fixed-size.
#pragma once

#include <cstdint>
#include <string_view>

#include "algo/core/status.hpp"
#include "algo/gait/gait_events.hpp"
#include "algo/gait/stride_parameters.hpp"
#include "app/device/frame_processor.hpp"

namespace stridecam::device {

enum class DeviceEventKind : std::uint8_t {
  kSessionStarted,
  kBackgroundLearned,
  kModelReady,
  kStopRequested,  // the runner pressed the button
  kSafeStop,       // long press: stop and hold in the safe state
  kCameraLost,
  kStorageFull,  // recording stopped; tracking goes on
  kError,
  kSafeState,  // entered the safe state (outside a session)
};

const char* device_event_name(DeviceEventKind kind);

struct DeviceEvent {
  static constexpr std::size_t kDetailCapacity = 120;
  DeviceEventKind kind = DeviceEventKind::kError;
  std::uint64_t frame = 0;   // the last frame processed when it happened
  std::int64_t time_ns = 0;  // sensor time (session events) or monotonic time
  StatusCode code = StatusCode::kOk;
  char detail[kDetailCapacity] = {};
};

// Makes an event with a printf-style detail (truncated, never allocates).
[[gnu::format(printf, 4, 5)]] DeviceEvent make_event(DeviceEventKind kind, std::uint64_t frame,
                                                     std::int64_t time_ns, const char* format, ...);

// Counted, never hidden: every frame the camera produced ends up in exactly
// one of captured-and-processed or one of the drop counters.
struct PipelineCounters {
  std::uint64_t frames_captured = 0;      // handed out by the camera
  std::uint64_t frames_settling = 0;      // skipped while exposure settled
  std::uint64_t frames_dropped_full = 0;  // processing was behind: no free buffer
  std::uint64_t camera_dropped = 0;       // lost inside the camera driver
  std::uint64_t frames_processed = 0;
  std::uint64_t valid_frames = 0;
  std::uint64_t link_frames_dropped = 0;     // the link's queue was full
  std::uint64_t storage_frames_dropped = 0;  // the recorder's queue was full
  std::uint64_t records_lost = 0;            // control records that found a queue full
};

struct SessionStartInfo {
  std::uint32_t session_number = 0;  // counts sessions since the service started
  int width = 0;
  int height = 0;
  double fps = 0.0;
};

enum class SessionEnd : std::uint8_t { kButton, kSafeStop, kCameraLost, kError, kShutdown };
const char* session_end_name(SessionEnd end);

struct SessionSummary {
  SessionEnd end = SessionEnd::kButton;
  PipelineCounters counters;
  std::int64_t first_timestamp_ns = 0;
  std::int64_t last_timestamp_ns = 0;
  bool storage_full = false;
  // The camera's roll the posted segment angles were levelled by at the end,
  // degrees times the runner's facing (LiveGaitDetector::camera_roll_deg;
  // 0 while none was known).
  double belt_roll_deg = 0;
};

class SessionSink {
 public:
  virtual ~SessionSink() = default;
  virtual void on_session_start(const SessionStartInfo& info) = 0;
  virtual void on_frame(const FrameResult& result) = 0;
  virtual void on_event(const DeviceEvent& event) = 0;
  virtual void on_status(const PipelineCounters& counters) = 0;
  virtual void on_session_end(const SessionSummary& summary) = 0;
  // The body model text (once per session, when tracking starts).
  virtual void on_model(std::string_view /*model_text*/) {}
  // The live gait detector's output: an event's time_s / frame and a
  // stride's strike times are sensor time in seconds and the camera's frame
  // number (fractional), like FrameResult's timestamp_ns and sequence; each
  // sink makes them session-relative as it does for frames.
  virtual void on_gait_event(const GaitEvent& /*event*/) {}
  virtual void on_stride(const Stride& /*stride*/) {}
  // True once the sink gave up for this session (the recorder on a full
  // disk); read by the pipeline thread, so implementations use an atomic.
  virtual bool gave_up() const { return false; }
};

// A sink that discards everything (rpicam-apps' null_* habit): the link when
// no serial port is configured.
class NullSessionSink final : public SessionSink {
 public:
  void on_session_start(const SessionStartInfo&) override {}
  void on_frame(const FrameResult&) override {}
  void on_event(const DeviceEvent&) override {}
  void on_status(const PipelineCounters&) override {}
  void on_session_end(const SessionSummary&) override {}
};

}  // namespace stridecam::device
