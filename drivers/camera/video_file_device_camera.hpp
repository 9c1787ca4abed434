// A recorded video as the device's camera (`stridecam replay`): one pass over
// the file, its frames handed out with the file's own timestamps and, when
// `realtime`, no earlier than they were filmed (counted from start()), so the
// link sees the clip at its own rate. After the last frame next() says
// kEndOfStream. Nothing is dropped here and next() never allocates beyond
// what the file reader does.
#pragma once

#include <chrono>
#include <memory>

#include "drivers/camera/device_camera.hpp"

namespace stridecam {

class VideoFileDeviceCamera final : public DeviceCamera, public FrameSource {
 public:
  VideoFileDeviceCamera(std::unique_ptr<FrameSource> video, bool realtime);

  Status start() override;
  void stop() override { started_ = false; }
  FrameSource& frames() override { return *this; }
  Status lock_exposure() override { return Status::ok(); }
  std::uint64_t dropped_frames() const override { return 0; }

  const VideoInfo& info() const override { return video_->info(); }
  Status next(Frame& frame) override;

 private:
  std::unique_ptr<FrameSource> video_;
  bool realtime_;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  std::int64_t first_timestamp_ns_ = -1;
};

}  // namespace stridecam
