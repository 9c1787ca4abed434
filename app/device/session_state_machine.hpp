// The device's session states and what moves between them, as pure logic:
//
//   idle --press--> learning background --learned--> generating model
//        --model ready--> tracking --press--> stopping --saved--> idle
//
// From any session state a press stops (to idle), a long press or an error
// stops into the safe state, and a lost camera stops (saving what was
// recorded) back to idle. A long press in idle also enters the safe state; any
// press leaves it. Inputs that do not apply in a state are ignored (counted),
// so no sequence of inputs can leave the machine undefined.
#pragma once

#include <cstdint>

#include "app/device/led_pattern.hpp"
#include "app/device/session_sink.hpp"

namespace stridecam::device {

enum class DeviceState : std::uint8_t {
  kIdle,
  kLearningBackground,
  kGeneratingModel,
  kTracking,
  kStopping,
  kSafe
};

enum class DeviceInput : std::uint8_t {
  kShortPress,
  kLongPress,
  kBackgroundLearned,
  kModelReady,
  kCameraLost,
  kError,
  kStartFailed,  // the session could not start (no camera)
  kStopped,      // the session is saved
};

const char* device_state_name(DeviceState state);
const char* device_input_name(DeviceInput input);
LedPattern led_pattern_for(DeviceState state);
bool is_session_state(DeviceState state);  // learning, generating or tracking

// What the controller must do after an input.
struct Reaction {
  bool accepted = false;  // false: ignored in this state
  bool start_session = false;
  bool stop_session = false;  // finish the session with `end`
  SessionEnd end = SessionEnd::kButton;
};

class SessionStateMachine {
 public:
  Reaction on(DeviceInput input);

  DeviceState state() const { return state_; }
  std::uint64_t ignored_inputs() const { return ignored_; }
  std::uint64_t transitions() const { return transitions_; }

 private:
  Reaction stop(SessionEnd end, DeviceState after);
  void go(DeviceState next);

  DeviceState state_ = DeviceState::kIdle;
  DeviceState after_stop_ = DeviceState::kIdle;
  std::uint64_t ignored_ = 0;
  std::uint64_t transitions_ = 0;
};

}  // namespace stridecam::device
