// The live camera for sessions: LibcameraSource opened once at start-up (so
// `stridecam run` can say at once that there is no camera), started and
// stopped per session, and reopened when a session lost it.
#pragma once

#include <memory>

#include "drivers/camera/device_camera.hpp"
#include "drivers/camera/libcamera_source.hpp"

namespace stridecam {

class LibcameraDeviceCamera final : public DeviceCamera {
 public:
  // kNotFound "no camera found..." when the board has none.
  static Result<std::unique_ptr<LibcameraDeviceCamera>> open(const CameraSettings& settings);

  Status start() override;
  void stop() override;
  FrameSource& frames() override { return *source_; }
  Status lock_exposure() override;
  std::uint64_t dropped_frames() const override;

 private:
  explicit LibcameraDeviceCamera(const CameraSettings& settings) : settings_(settings) {}

  CameraSettings settings_;
  std::unique_ptr<LibcameraSource> source_;
  bool started_ = false;
};

}  // namespace stridecam
