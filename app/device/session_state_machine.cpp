#include "app/device/session_state_machine.hpp"

namespace stridecam::device {

const char* device_state_name(DeviceState state) {
  switch (state) {
    case DeviceState::kIdle:
      return "idle";
    case DeviceState::kLearningBackground:
      return "learning_background";
    case DeviceState::kGeneratingModel:
      return "generating_model";
    case DeviceState::kTracking:
      return "tracking";
    case DeviceState::kStopping:
      return "stopping";
    case DeviceState::kSafe:
      return "safe";
  }
  return "unknown";
}

const char* device_input_name(DeviceInput input) {
  switch (input) {
    case DeviceInput::kShortPress:
      return "short_press";
    case DeviceInput::kLongPress:
      return "long_press";
    case DeviceInput::kBackgroundLearned:
      return "background_learned";
    case DeviceInput::kModelReady:
      return "model_ready";
    case DeviceInput::kCameraLost:
      return "camera_lost";
    case DeviceInput::kError:
      return "error";
    case DeviceInput::kStartFailed:
      return "start_failed";
    case DeviceInput::kStopped:
      return "stopped";
  }
  return "unknown";
}

LedPattern led_pattern_for(DeviceState state) {
  switch (state) {
    case DeviceState::kIdle:
      return LedPattern::kIdle;
    case DeviceState::kLearningBackground:
      return LedPattern::kLearning;
    case DeviceState::kGeneratingModel:
      return LedPattern::kGenerating;
    case DeviceState::kTracking:
      return LedPattern::kTracking;
    case DeviceState::kStopping:
      return LedPattern::kStopping;
    case DeviceState::kSafe:
      return LedPattern::kError;
  }
  return LedPattern::kError;
}

bool is_session_state(DeviceState state) {
  return state == DeviceState::kLearningBackground || state == DeviceState::kGeneratingModel ||
         state == DeviceState::kTracking;
}

void SessionStateMachine::go(DeviceState next) {
  state_ = next;
  ++transitions_;
}

Reaction SessionStateMachine::stop(SessionEnd end, DeviceState after) {
  after_stop_ = after;
  go(DeviceState::kStopping);
  return {true, false, true, end};
}

Reaction SessionStateMachine::on(DeviceInput input) {
  if (state_ == DeviceState::kIdle || state_ == DeviceState::kSafe) {
    if (state_ == DeviceState::kIdle && input == DeviceInput::kShortPress) {
      go(DeviceState::kLearningBackground);
      return {true, true, false, SessionEnd::kButton};
    }
    if (state_ == DeviceState::kIdle && input == DeviceInput::kLongPress) {
      go(DeviceState::kSafe);
      return {true, false, false, SessionEnd::kSafeStop};
    }
    if (state_ == DeviceState::kSafe &&
        (input == DeviceInput::kShortPress || input == DeviceInput::kLongPress)) {
      go(DeviceState::kIdle);
      return {true, false, false, SessionEnd::kButton};
    }
  } else if (state_ == DeviceState::kStopping) {
    if (input == DeviceInput::kStopped) {
      go(after_stop_);
      return {true, false, false, SessionEnd::kButton};
    }
  } else {  // a session state
    switch (input) {
      case DeviceInput::kShortPress:
        return stop(SessionEnd::kButton, DeviceState::kIdle);
      case DeviceInput::kLongPress:
        return stop(SessionEnd::kSafeStop, DeviceState::kSafe);
      case DeviceInput::kCameraLost:
        return stop(SessionEnd::kCameraLost, DeviceState::kIdle);
      case DeviceInput::kError:
        return stop(SessionEnd::kError, DeviceState::kSafe);
      case DeviceInput::kStartFailed:
        go(DeviceState::kSafe);
        return {true, false, false, SessionEnd::kError};
      case DeviceInput::kBackgroundLearned:
        if (state_ != DeviceState::kLearningBackground) break;
        go(DeviceState::kGeneratingModel);
        return {true, false, false, SessionEnd::kButton};
      case DeviceInput::kModelReady:
        if (state_ != DeviceState::kGeneratingModel) break;
        go(DeviceState::kTracking);
        return {true, false, false, SessionEnd::kButton};
      case DeviceInput::kStopped:
        break;
    }
  }
  ++ignored_;
  return {};
}

}  // namespace stridecam::device
