// The live camera as a FrameSource, through libcamera: one low-resolution
// YUV420 stream for processing (its Y, Cb and Cr planes are the frame), a fixed frame
// duration, buffers allocated and mapped once, requests re-queued with
// Request::reuse() — no allocation per frame (the `cam` app's habit). libcamera
// types stay in the .cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "drivers/camera/frame_source.hpp"

namespace stridecam {

struct CameraSettings {
  std::string camera_id;  // empty: the first camera libcamera lists
  int width = 320;        // processing stream
  int height = 240;
  int sensor_width = 0;   // sensor mode to select (0: libcamera's choice),
  int sensor_height = 0;  //   e.g. IMX708 1536x864 for 120 fps
  double fps = 120.0;
  int buffer_count = 8;         // 6-10
  int frame_timeout_ms = 2000;  // no frame for this long = camera lost
};

class LibcameraSource final : public FrameSource {
 public:
  // kNotFound when the board has no camera; kUnavailable when it is busy.
  static Result<std::unique_ptr<LibcameraSource>> open(const CameraSettings& settings);
  ~LibcameraSource() override;

  Status start();
  void stop();
  // After the background phase: freeze the current exposure, gain and colour
  // gains so the runner's arrival does not change the background's brightness.
  void lock_exposure_and_white_balance();

  const VideoInfo& info() const override;
  // Waits for the next frame; kUnavailable when the camera is lost (no frame
  // within frame_timeout_ms, or unplugged).
  Status next(Frame& frame) override;
  std::uint64_t dropped_frames() const;  // from gaps in the sensor's sequence numbers

  struct Impl;

 private:
  explicit LibcameraSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace stridecam
