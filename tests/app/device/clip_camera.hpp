// A DeviceCamera that replays a recorded clip (.y4m, e.g. from the synthetic
// generator) as the camera would see it: the clip's frames held in memory
// (read once, in the constructor) and handed out paced to `pace` x real time
// with the clip's own timestamps, so sensor time is the clip's whatever the
// pace (a slow emulator replays at a fraction of real time, and the
// pipeline's drops stay counted). After the last frame it goes on showing the
// clip's first (empty treadmill) frame: the runner stepped off. With
// `loop_from_frame` >= 0 it instead starts again at that frame, for long
// steady-state runs. Frames keep the clip's chroma (4:2:0) when it has it.
// next() never allocates.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/camera/device_camera.hpp"
#include "drivers/gpio/monotonic_clock.hpp"

namespace stridecam::device::testing {

struct ClipCameraSettings {
  std::string path;  // .y4m
  double pace = 1.0;
  std::int64_t loop_from_frame = -1;
};

class ClipCamera final : public DeviceCamera, public FrameSource {
 public:
  // Reads the clip; status() says whether it could.
  explicit ClipCamera(const ClipCameraSettings& settings);
  const Status& status() const { return status_; }

  Status start() override;
  void stop() override { started_ = false; }
  FrameSource& frames() override { return *this; }
  Status lock_exposure() override { return Status::ok(); }
  std::uint64_t dropped_frames() const override { return 0; }

  const VideoInfo& info() const override { return info_; }
  Status next(Frame& frame) override;

  std::int64_t clip_frames() const { return static_cast<std::int64_t>(frames_.size()); }
  // Frames handed out in the current session, and whether the clip has been shown whole.
  std::uint64_t delivered() const { return delivered_.load(); }
  bool clip_done() const { return delivered_.load() >= frames_.size(); }

 private:
  ClipCameraSettings settings_;
  Status status_;
  VideoInfo info_;
  std::vector<std::vector<std::uint8_t>> frames_;  // Y plane, then Cb and Cr when the clip has them
  bool has_chroma_ = false;
  SteadyClock clock_;
  std::int64_t start_ns_ = 0;
  std::uint64_t sequence_ = 0;
  std::atomic<std::uint64_t> delivered_{0};
  std::atomic<bool> started_{false};
};

}  // namespace stridecam::device::testing
