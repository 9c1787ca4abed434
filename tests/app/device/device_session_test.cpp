// The whole device loop — controller, pipeline threads, recorder — with a
// fake button on the real clock and a generated camera: the camera vanishes
// mid-session, the session is saved, the status is clear, the device is back
// in idle and the next press starts a new session.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/device/device_controller.hpp"
#include "drivers/gpio/fake_button.hpp"
#include "drivers/gpio/fake_led.hpp"
#include "tests/app/device/pipeline_rig.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam::device {
namespace {

using namespace stridecam::device::testing;
using stridecam::testing::fresh_test_dir;
constexpr std::int64_t kMs = 1'000'000;

TEST(DeviceSession, CameraLostMidSessionIsSavedAndTheDeviceReturnsToIdle) {
  GeneratedCameraSettings cam_settings;
  cam_settings.fps = 500;
  cam_settings.real_time = true;
  cam_settings.fail_after_frames = 400;  // unplugged 0.8 s into the session
  GeneratedCamera camera(cam_settings);
  ForegroundCountProcessor processor(quick_processor());
  CountingSink link;
  SessionStore store(fresh_test_dir("device_session_camera_lost"));
  ASSERT_TRUE(store.prepare().is_ok());
  SessionRecorder recorder(store, {});
  SessionPipeline pipeline(camera, processor, link, recorder, pipeline_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());

  SteadyClock clock;
  FakeButton button(clock);
  FakeLed led(clock);
  NullServiceNotifier notifier;
  DeviceController controller(clock, button, led, pipeline, notifier);
  ASSERT_TRUE(controller.start().is_ok());
  button.add_press(clock.now_ns() + 50 * kMs, 100 * kMs);
  auto step_until = [&](auto done) {
    return wait_for([&] {
      EXPECT_TRUE(controller.step().is_ok());
      return done();
    });
  };
  ASSERT_TRUE(step_until([&] { return controller.state() == DeviceState::kTracking; }));
  ASSERT_TRUE(step_until([&] { return controller.sessions_finished() == 1; }));
  EXPECT_EQ(controller.state(), DeviceState::kIdle);
  EXPECT_EQ(controller.led_pattern(), LedPattern::kIdle);
  EXPECT_EQ(controller.last_summary().end, SessionEnd::kCameraLost);

  const auto sessions = store.committed_sessions();
  ASSERT_EQ(sessions.size(), 1u) << recorder.last_error().message();
  const std::string events = stridecam::testing::read_file(sessions[0] + "/device_events.csv");
  EXPECT_NE(events.find("camera_lost,\"the camera was disconnected\""), std::string::npos)
      << events;
  EXPECT_NE(
      stridecam::testing::read_file(sessions[0] + "/summary.json").find("\"end\": \"camera_lost\""),
      std::string::npos);
  ASSERT_TRUE(wait_for([&] { return link.ends.load() == 1; }));
  EXPECT_TRUE(link.event_seen[static_cast<int>(DeviceEventKind::kCameraLost)].load());

  // Not wedged: the camera is back and a press starts the next session.
  camera.settings().fail_after_frames = -1;
  button.add_press(clock.now_ns() + 50 * kMs, 100 * kMs);
  ASSERT_TRUE(step_until([&] { return controller.state() == DeviceState::kTracking; }));
  button.add_press(clock.now_ns() + 10 * kMs, 100 * kMs);
  ASSERT_TRUE(step_until([&] { return controller.sessions_finished() == 2; }));
  EXPECT_EQ(controller.last_summary().end, SessionEnd::kButton);
  EXPECT_EQ(camera.starts(), 2);
  EXPECT_EQ(store.committed_sessions().size(), 2u);
}

}  // namespace
}  // namespace stridecam::device
