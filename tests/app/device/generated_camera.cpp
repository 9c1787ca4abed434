#include "tests/app/device/generated_camera.hpp"

#include <algorithm>

namespace stridecam::device::testing {

namespace {
constexpr int kChromaPadding = 16;  // bytes past each chroma row, as an ISP aligns rows
int chroma_width(int width) {
  return (width + 1) / 2;
}
int chroma_height(int height) {
  return (height + 1) / 2;
}
int chroma_stride(int width) {
  return chroma_width(width) + kChromaPadding;
}
}  // namespace

GeneratedCamera::GeneratedCamera(const GeneratedCameraSettings& settings)
    : settings_(settings), pixels_(static_cast<std::size_t>(settings.width) * settings.height) {
  info_ = {settings.width, settings.height, settings.fps, -1};
  if (settings.chroma)
    chroma_.resize(2 * static_cast<std::size_t>(chroma_stride(settings.width)) *
                   chroma_height(settings.height));
}

Status GeneratedCamera::start() {
  if (settings_.fail_start) return Status::error(StatusCode::kNotFound, "no camera found");
  sequence_ = 0;
  start_ns_ = clock_.now_ns();
  ++starts_;
  started_ = true;
  return Status::ok();
}

Status GeneratedCamera::next(Frame& frame) {
  if (!started_) return Status::error(StatusCode::kFailedPrecondition, "camera not started");
  if (settings_.fail_after_frames >= 0 &&
      sequence_ >= static_cast<std::uint64_t>(settings_.fail_after_frames)) {
    return Status::error(StatusCode::kUnavailable, "the camera was disconnected");
  }
  const auto period_ns = static_cast<std::int64_t>(1e9 / settings_.fps);
  const std::int64_t time_ns = static_cast<std::int64_t>(sequence_) * period_ns;
  if (settings_.real_time)
    clock_.sleep_until_ns(
        start_ns_ + static_cast<std::int64_t>(static_cast<double>(time_ns) / settings_.speedup));
  const int w = settings_.width, h = settings_.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      pixels_[static_cast<std::size_t>(y) * w + x] =
          static_cast<std::uint8_t>(40 + (x * 7 + y * 3) % 50);
  if (static_cast<std::int64_t>(sequence_) >= settings_.runner_from_frame) {
    // A block a quarter of the frame high, swinging left and right.
    const int block_w = std::max(4, w / 8), block_h = std::max(4, h / 3);
    const int phase = static_cast<int>(sequence_ % 60);
    const int x0 = w / 4 + (phase < 30 ? phase : 60 - phase) * (w / 2 - block_w) / 30;
    for (int y = h / 3; y < h / 3 + block_h && y < h; ++y)
      for (int x = x0; x < x0 + block_w && x < w; ++x)
        pixels_[static_cast<std::size_t>(y) * w + x] = 220;
  }
  frame.luma = {pixels_.data(), w, h, w};
  frame.u = frame.v = {};
  if (settings_.chroma) {
    const std::size_t half = chroma_.size() / 2;
    std::fill(chroma_.begin(), chroma_.begin() + static_cast<std::ptrdiff_t>(half),
              generated_cb(sequence_));
    std::fill(chroma_.begin() + static_cast<std::ptrdiff_t>(half), chroma_.end(),
              generated_cr(sequence_));
    frame.u = {chroma_.data(), chroma_width(w), chroma_height(h), chroma_stride(w)};
    frame.v = {chroma_.data() + half, chroma_width(w), chroma_height(h), chroma_stride(w)};
  }
  frame.timestamp_ns = time_ns;
  frame.sequence = sequence_;
  if (on_frame) on_frame(starts_, sequence_);
  ++sequence_;
  return Status::ok();
}

}  // namespace stridecam::device::testing
