#include "drivers/camera/libcamera_device_camera.hpp"

namespace stridecam {

Result<std::unique_ptr<LibcameraDeviceCamera>> LibcameraDeviceCamera::open(
    const CameraSettings& settings) {
  std::unique_ptr<LibcameraDeviceCamera> camera(new LibcameraDeviceCamera(settings));
  auto source = LibcameraSource::open(settings);
  if (!source) return source.status();
  camera->source_ = std::move(source.value());
  return camera;
}

Status LibcameraDeviceCamera::start() {
  if (source_ != nullptr) {
    if (Status s = source_->start(); s) {
      started_ = true;
      return s;
    }
  }
  // The camera was lost in an earlier session (or never came up): reopen.
  source_.reset();
  auto reopened = LibcameraSource::open(settings_);
  if (!reopened) return reopened.status();
  source_ = std::move(reopened.value());
  STRIDECAM_RETURN_IF_ERROR(source_->start());
  started_ = true;
  return Status::ok();
}

void LibcameraDeviceCamera::stop() {
  if (source_ != nullptr && started_) source_->stop();
  started_ = false;
}

Status LibcameraDeviceCamera::lock_exposure() {
  if (source_ != nullptr) source_->lock_exposure_and_white_balance();
  return Status::ok();
}

std::uint64_t LibcameraDeviceCamera::dropped_frames() const {
  return source_ != nullptr ? source_->dropped_frames() : 0;
}

}  // namespace stridecam
