#include "app/device/device_controller.hpp"

#include <algorithm>
#include <cstdio>

namespace stridecam::device {

DeviceController::DeviceController(MonotonicClock& clock, ButtonInput& button, LedOutput& led,
                                   SessionRunner& runner, ServiceNotifier& notifier,
                                   const ControllerSettings& settings)
    : clock_(clock),
      button_(button),
      runner_(runner),
      notifier_(notifier),
      settings_(settings),
      debouncer_(settings.debounce),
      led_(led) {}

Status DeviceController::start() {
  auto pressed = button_.read_pressed();
  if (!pressed) return pressed.status();
  debouncer_ = ButtonDebouncer(settings_.debounce, pressed.value());
  const std::int64_t now_ns = clock_.now_ns();
  led_.set_pattern(led_pattern_for(machine_.state()), now_ns);
  next_watchdog_ns_ = now_ns;
  feed_watchdog(now_ns);
  notifier_.status("idle: press the button to start a session");
  notifier_.ready();
  return Status::ok();
}

void DeviceController::feed_watchdog(std::int64_t now_ns) {
  const std::int64_t period_ns = notifier_.watchdog_period_ns();
  if (period_ns <= 0 || now_ns < next_watchdog_ns_) return;
  notifier_.watchdog();
  next_watchdog_ns_ = now_ns + period_ns;
}

Status DeviceController::step() {
  std::int64_t now_ns = clock_.now_ns();
  std::int64_t deadline_ns = now_ns + settings_.poll_period_ns;
  deadline_ns = std::min(deadline_ns, debouncer_.next_deadline_ns());
  deadline_ns = std::min(deadline_ns, led_.next_change_ns(now_ns));
  ButtonEdge edge;
  auto got = button_.wait_edge(deadline_ns - now_ns, edge);
  if (!got) {
    if (is_session_state(machine_.state())) handle(DeviceInput::kError);
    return got.status();
  }
  if (got.value()) debouncer_.on_edge(edge);
  now_ns = clock_.now_ns();
  debouncer_.advance_to(now_ns);
  ButtonGesture gesture;
  while (debouncer_.pop(gesture))
    handle(gesture == ButtonGesture::kShortPress ? DeviceInput::kShortPress
                                                 : DeviceInput::kLongPress);
  check_session();
  now_ns = clock_.now_ns();
  led_.update(now_ns);
  feed_watchdog(now_ns);
  return Status::ok();
}

Status DeviceController::run(const std::atomic<bool>& quit) {
  Status status;
  while (!quit.load() && status.is_ok())
    status = step();
  if (is_session_state(machine_.state())) finish(SessionEnd::kShutdown);
  notifier_.stopping();
  return status;
}

void DeviceController::check_session() {
  if (!is_session_state(machine_.state())) return;
  const PipelineProgress p = runner_.progress();
  const std::int64_t now_ns = clock_.now_ns();
  if (p.frames_captured != last_frames_captured_) {
    last_frames_captured_ = p.frames_captured;
    last_frame_seen_ns_ = now_ns;
  }
  if (p.camera_lost || now_ns - last_frame_seen_ns_ > settings_.camera_stall_ns) {
    handle(DeviceInput::kCameraLost);
    return;
  }
  if (p.failed) {
    handle(DeviceInput::kError);
    return;
  }
  if (machine_.state() == DeviceState::kLearningBackground &&
      p.phase != ProcessingPhase::kLearningBackground)
    handle(DeviceInput::kBackgroundLearned);
  if (machine_.state() == DeviceState::kGeneratingModel && p.phase == ProcessingPhase::kTracking)
    handle(DeviceInput::kModelReady);
}

void DeviceController::finish(SessionEnd end) {
  led_.set_pattern(LedPattern::kStopping, clock_.now_ns());
  notifier_.status("stopping: saving the session");
  // Saving may take seconds (camera frame timeout, fsync): feed the watchdog
  // on both sides of it.
  if (notifier_.watchdog_period_ns() > 0) notifier_.watchdog();
  last_summary_ = runner_.finish_session(end);
  if (notifier_.watchdog_period_ns() > 0) notifier_.watchdog();
  ++sessions_finished_;
  if (settings_.log_transitions) {
    const PipelineCounters& c = last_summary_.counters;
    std::fprintf(stderr,
                 "stridecam run: session ended (%s): %llu frames processed, %llu dropped "
                 "(pipeline full), %llu link drops, %llu storage drops%s\n",
                 session_end_name(end), static_cast<unsigned long long>(c.frames_processed),
                 static_cast<unsigned long long>(c.frames_dropped_full),
                 static_cast<unsigned long long>(c.link_frames_dropped),
                 static_cast<unsigned long long>(c.storage_frames_dropped),
                 last_summary_.storage_full ? ", storage full" : "");
  }
  handle(DeviceInput::kStopped);
}

void DeviceController::handle(DeviceInput input) {
  const DeviceState before = machine_.state();
  const Reaction reaction = machine_.on(input);
  if (!reaction.accepted) return;
  if (settings_.log_transitions) {
    std::fprintf(stderr, "stridecam run: %s -> %s (%s)\n", device_state_name(before),
                 device_state_name(machine_.state()), device_input_name(input));
  }
  const std::int64_t now_ns = clock_.now_ns();
  if (reaction.start_session) {
    const Status started = runner_.start_session();
    if (!started) {
      std::fprintf(stderr, "stridecam run: cannot start a session: %.*s\n",
                   static_cast<int>(started.message().size()), started.message().data());
      DeviceEvent event =
          make_event(DeviceEventKind::kError, 0, now_ns, "%.*s",
                     static_cast<int>(started.message().size()), started.message().data());
      event.code = started.code();
      runner_.post_idle_event(event);
      handle(DeviceInput::kStartFailed);
      return;
    }
    ++sessions_started_;
    last_frames_captured_ = 0;
    last_frame_seen_ns_ = now_ns;
  }
  if (reaction.stop_session) {
    finish(reaction.end);
    return;  // finish() handled kStopped, which set the LED
  }
  if (machine_.state() == DeviceState::kSafe && before != DeviceState::kStopping) {
    runner_.post_idle_event(make_event(DeviceEventKind::kSafeState, 0, now_ns, "safe state (%s)",
                                       device_input_name(input)));
  } else if (machine_.state() == DeviceState::kSafe) {
    runner_.post_idle_event(
        make_event(DeviceEventKind::kSafeState, 0, now_ns, "safe state after the session"));
  }
  led_.set_pattern(led_pattern_for(machine_.state()), now_ns);
  notifier_.status(device_state_name(machine_.state()));
}

}  // namespace stridecam::device
