#include "tests/app/device/clip_camera.hpp"

#include "drivers/camera/y4m_file_source.hpp"

namespace stridecam::device::testing {

ClipCamera::ClipCamera(const ClipCameraSettings& settings) : settings_(settings) {
  auto source = Y4mFileSource::open(settings.path);
  if (!source) {
    status_ = source.status();
    return;
  }
  info_ = source.value()->info();
  Frame frame;
  for (;;) {
    const Status s = source.value()->next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    if (!s) {
      status_ = s;
      return;
    }
    has_chroma_ = frame.yuv().has_chroma();
    std::vector<std::uint8_t>& planes = frames_.emplace_back();
    for (const ConstGrayView plane : {frame.luma, frame.u, frame.v}) {
      for (int y = 0; y < plane.height; ++y)
        planes.insert(planes.end(), plane.row(y), plane.row(y) + plane.width);
    }
  }
  info_.frame_count = -1;  // a camera, not a file
  if (frames_.empty()) status_ = Status::error(StatusCode::kDataLoss, "the clip has no frames");
}

Status ClipCamera::start() {
  if (!status_) return status_;
  sequence_ = 0;
  delivered_ = 0;
  start_ns_ = clock_.now_ns();
  started_ = true;
  return Status::ok();
}

Status ClipCamera::next(Frame& frame) {
  if (!started_) return Status::error(StatusCode::kFailedPrecondition, "camera not started");
  const double time_s = static_cast<double>(sequence_) / info_.fps;
  clock_.sleep_until_ns(start_ns_ + static_cast<std::int64_t>(time_s / settings_.pace * 1e9));
  const std::uint64_t n = frames_.size();
  std::uint64_t index = sequence_;
  if (index >= n) {
    const auto loop = static_cast<std::uint64_t>(settings_.loop_from_frame);
    index = settings_.loop_from_frame >= 0 ? loop + (index - n) % (n - loop) : 0;
  }
  const std::uint8_t* planes = frames_[index].data();
  frame.luma = {planes, info_.width, info_.height, info_.width};
  frame.u = frame.v = {};
  if (has_chroma_) {
    const int cw = (info_.width + 1) / 2, ch = (info_.height + 1) / 2;
    const std::uint8_t* cb = planes + static_cast<std::ptrdiff_t>(info_.width) * info_.height;
    frame.u = {cb, cw, ch, cw};
    frame.v = {cb + static_cast<std::ptrdiff_t>(cw) * ch, cw, ch, cw};
  }
  frame.timestamp_ns = static_cast<std::int64_t>(time_s * 1e9);
  frame.sequence = sequence_++;
  delivered_.store(sequence_);
  return Status::ok();
}

}  // namespace stridecam::device::testing
