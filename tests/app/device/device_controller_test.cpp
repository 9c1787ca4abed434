// The controller on a virtual clock with a fake button, LED and session
// runner: minutes of button scripts run in microseconds.
#include "app/device/device_controller.hpp"

#include <gtest/gtest.h>

#include <random>

#include "drivers/gpio/fake_button.hpp"
#include "drivers/gpio/fake_led.hpp"

namespace stridecam::device {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class FakeRunner final : public SessionRunner {
 public:
  Status start_session() override {
    if (fail_start) return Status::error(StatusCode::kNotFound, "no camera found");
    ++starts;
    progress_ = {};
    progress_.running = true;
    return Status::ok();
  }
  PipelineProgress progress() const override {
    PipelineProgress p = progress_;
    p.frames_captured = ++polls_;  // frames keep coming unless stalled
    if (stalled) p.frames_captured = 1;
    return p;
  }
  Status failure() const override { return Status::ok(); }
  SessionSummary finish_session(SessionEnd end) override {
    ++finishes;
    last_end = end;
    progress_.running = false;
    return {};
  }
  void post_idle_event(const DeviceEvent& e) override {
    ++idle_events;
    last_idle_event = e.kind;
  }

  PipelineProgress progress_;
  mutable std::uint64_t polls_ = 0;
  bool fail_start = false;
  bool stalled = false;
  int starts = 0, finishes = 0, idle_events = 0;
  SessionEnd last_end = SessionEnd::kShutdown;
  DeviceEventKind last_idle_event = DeviceEventKind::kError;
};

struct Rig {
  VirtualClock clock{1'000 * kMs};
  FakeButton button{clock};
  FakeLed led{clock};
  FakeRunner runner;
  NullServiceNotifier notifier;
  ControllerSettings settings = [] {
    ControllerSettings s;
    s.log_transitions = false;
    return s;
  }();
  DeviceController controller{clock, button, led, runner, notifier, settings};

  void run_until(std::int64_t time_ns) {
    while (clock.now_ns() < time_ns)
      ASSERT_TRUE(controller.step().is_ok());
  }
  std::int64_t at(std::int64_t ms) const { return 1'000 * kMs + ms * kMs; }
};

TEST(DeviceController, PressLearnModelTrackPressIdle) {
  Rig rig;
  ASSERT_TRUE(rig.controller.start().is_ok());
  EXPECT_EQ(rig.controller.led_pattern(), LedPattern::kIdle);
  rig.button.add_press(rig.at(100), 150 * kMs);
  rig.run_until(rig.at(400));
  EXPECT_EQ(rig.controller.state(), DeviceState::kLearningBackground);
  EXPECT_EQ(rig.controller.led_pattern(), LedPattern::kLearning);
  EXPECT_EQ(rig.runner.starts, 1);
  rig.runner.progress_.phase = ProcessingPhase::kTracking;  // both phases pass between polls
  rig.run_until(rig.at(500));
  EXPECT_EQ(rig.controller.state(), DeviceState::kTracking);
  EXPECT_EQ(rig.controller.led_pattern(), LedPattern::kTracking);
  rig.button.add_press(rig.at(10'000), 100 * kMs);
  rig.run_until(rig.at(10'500));
  EXPECT_EQ(rig.controller.state(), DeviceState::kIdle);
  EXPECT_EQ(rig.runner.finishes, 1);
  EXPECT_EQ(rig.runner.last_end, SessionEnd::kButton);
  EXPECT_EQ(rig.controller.led_pattern(), LedPattern::kIdle);
}

TEST(DeviceController, LongPressSafeStopsAndShowsTheErrorPattern) {
  Rig rig;
  ASSERT_TRUE(rig.controller.start().is_ok());
  rig.button.add_press(rig.at(100), 100 * kMs);
  rig.button.add_press(rig.at(1'000), 2'500 * kMs);  // held 2.5 s
  rig.run_until(rig.at(3'100));
  EXPECT_EQ(rig.controller.state(), DeviceState::kSafe);
  EXPECT_EQ(rig.runner.last_end, SessionEnd::kSafeStop);
  EXPECT_EQ(rig.controller.led_pattern(), LedPattern::kError);
  EXPECT_EQ(rig.runner.last_idle_event, DeviceEventKind::kSafeState) << "the status packet";
  rig.run_until(rig.at(4'000));  // the long press's release is not a press
  EXPECT_EQ(rig.controller.state(), DeviceState::kSafe);
  rig.button.add_press(rig.at(5'000), 100 * kMs);
  rig.run_until(rig.at(5'300));
  EXPECT_EQ(rig.controller.state(), DeviceState::kIdle);
}

TEST(DeviceController, CameraLostOrStalledSavesAndReturnsToIdle) {
  Rig rig;
  ASSERT_TRUE(rig.controller.start().is_ok());
  rig.button.add_press(rig.at(100), 100 * kMs);
  rig.run_until(rig.at(500));
  rig.runner.progress_.camera_lost = true;
  rig.run_until(rig.at(600));
  EXPECT_EQ(rig.controller.state(), DeviceState::kIdle);
  EXPECT_EQ(rig.runner.last_end, SessionEnd::kCameraLost);

  rig.button.add_press(rig.at(1'000), 100 * kMs);
  rig.run_until(rig.at(1'300));
  ASSERT_EQ(rig.controller.state(), DeviceState::kLearningBackground);
  rig.runner.stalled = true;  // no error, just no frames
  rig.run_until(rig.at(1'300 + 3'100));
  EXPECT_EQ(rig.controller.state(), DeviceState::kIdle);
  EXPECT_EQ(rig.runner.finishes, 2);
  EXPECT_EQ(rig.runner.last_end, SessionEnd::kCameraLost);
}

TEST(DeviceController, NoCameraAtPressGoesToSafeWithAStatus) {
  Rig rig;
  rig.runner.fail_start = true;
  ASSERT_TRUE(rig.controller.start().is_ok());
  rig.button.add_press(rig.at(100), 100 * kMs);
  rig.run_until(rig.at(400));
  EXPECT_EQ(rig.controller.state(), DeviceState::kSafe);
  EXPECT_EQ(rig.runner.finishes, 0);
  EXPECT_GE(rig.runner.idle_events, 2);  // the error, then the safe state
}

TEST(DeviceController, ButtonGoneFinishesTheSessionAndReportsIt) {
  Rig rig;
  ASSERT_TRUE(rig.controller.start().is_ok());
  rig.button.add_press(rig.at(100), 100 * kMs);
  rig.run_until(rig.at(400));
  rig.button.unplug();
  const Status s = rig.controller.step();
  EXPECT_EQ(s.code(), StatusCode::kUnavailable);
  EXPECT_EQ(rig.runner.finishes, 1);
  EXPECT_EQ(rig.runner.last_end, SessionEnd::kError);
}

// 1000 random edges: the machine must end in a defined state that agrees
// with what the runner was told, and settle once the button is quiet.
void bounce_storm(std::uint32_t seed, std::int64_t max_gap_ms) {
  Rig rig;
  ASSERT_TRUE(rig.controller.start().is_ok());
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::int64_t> gap(0, max_gap_ms * kMs);
  std::int64_t t = rig.at(100);
  bool pressed = false;
  for (int i = 0; i < 1000; ++i) {
    t += gap(rng);
    pressed = !pressed;
    ASSERT_TRUE(rig.button.add_edge(pressed, t));
  }
  if (pressed) rig.button.add_edge(false, t + kMs);
  rig.run_until(t + 10'000 * kMs);
  const DeviceState s = rig.controller.state();
  EXPECT_NE(s, DeviceState::kStopping) << "stopping always completes";
  EXPECT_LE(static_cast<int>(s), static_cast<int>(DeviceState::kSafe));
  const bool running = rig.runner.progress_.running;
  EXPECT_EQ(running, is_session_state(s));
  EXPECT_EQ(rig.runner.starts, rig.runner.finishes + (running ? 1 : 0));
  EXPECT_EQ(rig.button.pending(), 0u);
  EXPECT_EQ(rig.controller.debouncer().gestures_dropped(), 0u);
  EXPECT_EQ(rig.controller.led_pattern(), led_pattern_for(s));
  // Quiet now: nothing changes any more.
  const auto transitions = rig.controller.machine().transitions();
  rig.run_until(t + 20'000 * kMs);
  EXPECT_EQ(rig.controller.machine().transitions(), transitions);
}

TEST(DeviceController, BounceStormOfFastEdgesStartsNothing) {
  Rig rig;
  ASSERT_TRUE(rig.controller.start().is_ok());
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::int64_t> gap(0, 29 * kMs);  // all under the debounce
  std::int64_t t = rig.at(100);
  for (int i = 0; i < 1000; ++i)
    rig.button.add_edge(i % 2 == 0, t += gap(rng));
  rig.button.add_edge(false, t + kMs);
  rig.run_until(t + 5'000 * kMs);
  EXPECT_EQ(rig.controller.state(), DeviceState::kIdle);
  EXPECT_EQ(rig.runner.starts, 0);
}

TEST(DeviceController, BounceStormOfRandomEdgesEndsDefined) {
  for (std::uint32_t seed : {1u, 2u, 3u, 4u, 5u}) {
    SCOPED_TRACE(seed);
    bounce_storm(seed, 300);  // mixes bounces, short presses and long presses
    bounce_storm(seed + 100, 3000);
  }
}

}  // namespace
}  // namespace stridecam::device
