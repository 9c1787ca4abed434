// The control thread of `stridecam run`: reads the button, runs the session
// state machine, starts and finishes sessions on the SessionRunner, plays the
// LED pattern of each state and feeds the service watchdog. Every wait is
// bounded by the next debounce, LED or poll deadline, so a lost camera or a
// silent link is noticed within one poll period and never wedges the loop.
#pragma once

#include <atomic>
#include <cstdint>

#include "app/device/led_pattern.hpp"
#include "app/device/session_runner.hpp"
#include "app/device/session_state_machine.hpp"
#include "board/systemd/service_notifier.hpp"
#include "drivers/gpio/button_debouncer.hpp"
#include "drivers/gpio/button_input.hpp"
#include "drivers/gpio/led_output.hpp"
#include "drivers/gpio/monotonic_clock.hpp"

namespace stridecam::device {

struct ControllerSettings {
  DebounceSettings debounce;
  std::int64_t poll_period_ns = 20'000'000;
  // No new frame for this long during a session counts as a lost camera.
  std::int64_t camera_stall_ns = 3'000'000'000;
  bool log_transitions = true;  // one line on stderr per state change (the journal)
};

class DeviceController {
 public:
  DeviceController(MonotonicClock& clock, ButtonInput& button, LedOutput& led,
                   SessionRunner& runner, ServiceNotifier& notifier,
                   const ControllerSettings& settings = {});

  // Reads the button's level, lights the idle pattern, says READY=1.
  Status start();
  // One pass: waits (bounded) for a button edge, then handles gestures,
  // session progress, the LED and the watchdog. An error only when the button
  // itself is gone; the session is finished (saved) first.
  Status step();
  // step() until `quit` becomes true or step() fails; finishes a running session.
  Status run(const std::atomic<bool>& quit);

  DeviceState state() const { return machine_.state(); }
  const SessionStateMachine& machine() const { return machine_; }
  const ButtonDebouncer& debouncer() const { return debouncer_; }
  LedPattern led_pattern() const { return led_.pattern(); }
  std::uint64_t sessions_started() const { return sessions_started_; }
  std::uint64_t sessions_finished() const { return sessions_finished_; }
  const SessionSummary& last_summary() const { return last_summary_; }

 private:
  void handle(DeviceInput input);
  void check_session();
  void finish(SessionEnd end);
  void feed_watchdog(std::int64_t now_ns);

  MonotonicClock& clock_;
  ButtonInput& button_;
  SessionRunner& runner_;
  ServiceNotifier& notifier_;
  ControllerSettings settings_;
  ButtonDebouncer debouncer_;
  LedPatternPlayer led_;
  SessionStateMachine machine_;
  std::uint64_t sessions_started_ = 0;
  std::uint64_t sessions_finished_ = 0;
  SessionSummary last_summary_;
  std::uint64_t last_frames_captured_ = 0;
  std::int64_t last_frame_seen_ns_ = 0;
  std::int64_t next_watchdog_ns_ = 0;
};

}  // namespace stridecam::device
