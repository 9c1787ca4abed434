#include "app/device/session_sink.hpp"

#include <cstdarg>
#include <cstdio>

namespace stridecam::device {

const char* device_event_name(DeviceEventKind kind) {
  switch (kind) {
    case DeviceEventKind::kSessionStarted:
      return "session_started";
    case DeviceEventKind::kBackgroundLearned:
      return "background_learned";
    case DeviceEventKind::kModelReady:
      return "model_ready";
    case DeviceEventKind::kStopRequested:
      return "stop_requested";
    case DeviceEventKind::kSafeStop:
      return "safe_stop";
    case DeviceEventKind::kCameraLost:
      return "camera_lost";
    case DeviceEventKind::kStorageFull:
      return "storage_full";
    case DeviceEventKind::kError:
      return "error";
    case DeviceEventKind::kSafeState:
      return "safe_state";
  }
  return "unknown";
}

const char* session_end_name(SessionEnd end) {
  switch (end) {
    case SessionEnd::kButton:
      return "button";
    case SessionEnd::kSafeStop:
      return "safe_stop";
    case SessionEnd::kCameraLost:
      return "camera_lost";
    case SessionEnd::kError:
      return "error";
    case SessionEnd::kShutdown:
      return "shutdown";
  }
  return "unknown";
}

DeviceEvent make_event(DeviceEventKind kind, std::uint64_t frame, std::int64_t time_ns,
                       const char* format, ...) {
  DeviceEvent event;
  event.kind = kind;
  event.frame = frame;
  event.time_ns = time_ns;
  va_list args;
  va_start(args, format);
  std::vsnprintf(event.detail, sizeof event.detail, format, args);
  va_end(args);
  return event;
}

}  // namespace stridecam::device
