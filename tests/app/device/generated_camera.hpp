// A DeviceCamera for tests: generates frames of an empty "treadmill" (a fixed
// texture) into which a bright "runner" block walks from a chosen frame on.
// Optionally paced in real time and in colour; can fail after N frames (unplugged) and
// calls a hook per frame (from the capture thread) so tests can act at a
// given frame. Buffers are allocated once, in the constructor.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "drivers/camera/device_camera.hpp"
#include "drivers/gpio/monotonic_clock.hpp"

namespace stridecam::device::testing {

struct GeneratedCameraSettings {
  int width = 160;
  int height = 120;
  double fps = 120.0;
  bool real_time = false;  // sleep until each frame's time
  double speedup = 1.0;    // with real_time: run this many times faster
  std::int64_t runner_from_frame = 40;
  std::int64_t fail_after_frames = -1;  // -1: never; else next() fails from then on
  bool fail_start = false;              // start() says there is no camera
  // Cb/Cr planes too (4:2:0, rows padded as a camera's are): Cb is the frame's
  // sequence number (mod 256) everywhere, Cr 255 minus it.
  bool chroma = false;
};

inline std::uint8_t generated_cb(std::uint64_t sequence) {
  return static_cast<std::uint8_t>(sequence & 0xFF);
}
inline std::uint8_t generated_cr(std::uint64_t sequence) {
  return static_cast<std::uint8_t>(255 - (sequence & 0xFF));
}

class GeneratedCamera final : public DeviceCamera, public FrameSource {
 public:
  explicit GeneratedCamera(const GeneratedCameraSettings& settings);

  Status start() override;
  void stop() override { started_ = false; }
  FrameSource& frames() override { return *this; }
  Status lock_exposure() override {
    ++locks_;
    return Status::ok();
  }
  std::uint64_t dropped_frames() const override { return 0; }

  const VideoInfo& info() const override { return info_; }
  Status next(Frame& frame) override;

  // Called with (session number from 1, frame sequence) for every frame handed out.
  std::function<void(int, std::uint64_t)> on_frame;
  GeneratedCameraSettings& settings() { return settings_; }
  int starts() const { return starts_; }
  int exposure_locks() const { return locks_; }

 private:
  GeneratedCameraSettings settings_;
  VideoInfo info_;
  std::vector<std::uint8_t> pixels_;
  std::vector<std::uint8_t> chroma_;  // the padded Cb rows, then the Cr rows
  std::uint64_t sequence_ = 0;
  std::int64_t start_ns_ = 0;
  SteadyClock clock_;
  std::atomic<bool> started_{false};
  int starts_ = 0;
  int locks_ = 0;
};

// The first `count` frames of a generated camera, then the end of the "file".
class GeneratedClip final : public FrameSource {
 public:
  GeneratedClip(GeneratedCamera& camera, std::uint64_t count) : camera_(camera), count_(count) {
    (void)camera_.start();
  }
  const VideoInfo& info() const override { return camera_.info(); }
  Status next(Frame& frame) override {
    if (delivered_ == count_) return Status::error(StatusCode::kEndOfStream, "end of video");
    ++delivered_;
    return camera_.next(frame);
  }

 private:
  GeneratedCamera& camera_;
  std::uint64_t count_;
  std::uint64_t delivered_ = 0;
};

}  // namespace stridecam::device::testing
