// A SessionPipeline on a generated camera with the stand-in processor, a
// recorder into a test folder and a test link sink: what the device runs,
// with the hardware replaced.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "app/device/foreground_count_processor.hpp"
#include "app/device/session_pipeline.hpp"
#include "app/device/session_recorder.hpp"
#include "drivers/storage/session_store.hpp"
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

inline PipelineSettings pipeline_settings_for(const GeneratedCameraSettings& camera) {
  PipelineSettings s;
  s.width = camera.width;
  s.height = camera.height;
  s.fps = camera.fps;
  s.exposure_settle_frames = 3;
  return s;
}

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
