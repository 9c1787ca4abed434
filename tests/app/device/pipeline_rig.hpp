// A SessionPipeline on a generated camera with the cheap test processor, a
// recorder into a test folder and a test link sink: what the device runs,
// with the hardware replaced.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "app/device/device_controller.hpp"
#include "app/device/session_pipeline.hpp"
#include "app/device/session_recorder.hpp"
#include "drivers/gpio/fake_button.hpp"
#include "drivers/gpio/fake_led.hpp"
#include "drivers/storage/session_store.hpp"
#include "tests/app/device/foreground_count_processor.hpp"
#include "tests/app/device/generated_camera.hpp"
#include "tests/app/device/test_sinks.hpp"

namespace stridecam::device::testing {

inline ForegroundCountSettings quick_processor() {
  ForegroundCountSettings s;
  s.background_frames = 10;
  s.model_frames = 5;
  s.min_foreground_px = 100;
  return s;
}

inline PipelineSettings pipeline_settings_for(int width, int height, double fps) {
  PipelineSettings s;
  s.width = width;
  s.height = height;
  s.fps = fps;
  s.exposure_settle_frames = 3;
  return s;
}

inline PipelineSettings pipeline_settings_for(const GeneratedCameraSettings& camera) {
  return pipeline_settings_for(camera.width, camera.height, camera.fps);
}

// `stridecam replay`'s: a finite source (no frame dropped), no settling.
inline PipelineSettings replay_settings_for(const GeneratedCameraSettings& camera) {
  PipelineSettings s = pipeline_settings_for(camera);
  s.exposure_settle_frames = 0;
  s.finite_source = true;
  return s;
}

inline ControllerSettings quiet_controller() {
  ControllerSettings s;
  s.log_transitions = false;
  return s;
}

// The device's control loop on the real clock with a fake button and LED.
struct ControllerRig {
  explicit ControllerRig(SessionRunner& runner)
      : controller(clock, button, led, runner, notifier, quiet_controller()) {}
  // A 100 ms press starting `delay_ns` from now.
  void press_after(std::int64_t delay_ns) {
    button.add_press(clock.now_ns() + delay_ns, 100'000'000);
  }

  SteadyClock clock;
  FakeButton button{clock};
  FakeLed led{clock};
  NullServiceNotifier notifier;
  DeviceController controller;
};

// Waits (polling, bounded) until `done()`; false on timeout.
template <typename Predicate>
bool wait_for(Predicate done, int timeout_ms = 60'000) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace stridecam::device::testing
