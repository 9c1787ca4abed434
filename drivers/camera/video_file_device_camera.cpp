#include "drivers/camera/video_file_device_camera.hpp"

#include <thread>

namespace stridecam {

VideoFileDeviceCamera::VideoFileDeviceCamera(std::unique_ptr<FrameSource> video, bool realtime)
    : video_(std::move(video)), realtime_(realtime) {}

Status VideoFileDeviceCamera::start() {
  start_ = std::chrono::steady_clock::now();
  first_timestamp_ns_ = -1;
  started_ = true;
  return Status::ok();
}

Status VideoFileDeviceCamera::next(Frame& frame) {
  if (!started_) return Status::error(StatusCode::kFailedPrecondition, "camera not started");
  STRIDECAM_RETURN_IF_ERROR(video_->next(frame));
  if (first_timestamp_ns_ < 0) first_timestamp_ns_ = frame.timestamp_ns;
  if (realtime_) {
    std::this_thread::sleep_until(
        start_ + std::chrono::nanoseconds(frame.timestamp_ns - first_timestamp_ns_));
  }
  return Status::ok();
}

}  // namespace stridecam
