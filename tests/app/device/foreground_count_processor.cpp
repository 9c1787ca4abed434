#include "tests/app/device/foreground_count_processor.hpp"

#include <cstdio>
#include <cstdlib>

namespace stridecam::device::testing {

Status ForegroundCountProcessor::configure(int width, int height) {
  if (width <= 0 || height <= 0 || settings_.background_frames <= 0 ||
      settings_.background_frames > 255) {
    return Status::error(StatusCode::kInvalidArgument, "bad processor configuration");
  }
  width_ = width;
  height_ = height;
  sum_.assign(static_cast<std::size_t>(width) * height, 0);
  background_.assign(sum_.size(), 0);
  begin_session();
  return Status::ok();
}

void ForegroundCountProcessor::begin_session() {
  std::fill(sum_.begin(), sum_.end(), 0);
  frames_seen_ = 0;
  model_streak_ = 0;
  phase_ = ProcessingPhase::kLearningBackground;
}

std::uint32_t ForegroundCountProcessor::count_foreground(const Frame& frame) const {
  std::uint32_t count = 0;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = frame.luma.row(y);
    const std::uint8_t* bg = background_.data() + static_cast<std::size_t>(y) * width_;
    for (int x = 0; x < width_; ++x)
      count += std::abs(row[x] - bg[x]) > settings_.difference_threshold;
  }
  return count;
}

void ForegroundCountProcessor::process(const Frame& frame, FrameResult& result) {
  result = FrameResult{};
  result.sequence = frame.sequence;
  result.timestamp_ns = frame.timestamp_ns;
  if (!frame.luma.same_size(width_, height_)) {
    result.phase = phase_;
    return;  // a frame of the wrong size is reported invalid, not processed
  }
  if (phase_ == ProcessingPhase::kLearningBackground) {
    for (int y = 0; y < height_; ++y) {
      const std::uint8_t* row = frame.luma.row(y);
      std::uint16_t* acc = sum_.data() + static_cast<std::size_t>(y) * width_;
      for (int x = 0; x < width_; ++x)
        acc[x] = static_cast<std::uint16_t>(acc[x] + row[x]);
    }
    if (++frames_seen_ == settings_.background_frames) {
      for (std::size_t i = 0; i < sum_.size(); ++i)
        background_[i] = static_cast<std::uint8_t>(sum_[i] / settings_.background_frames);
      phase_ = ProcessingPhase::kGeneratingModel;
    }
    result.phase = ProcessingPhase::kLearningBackground;
    return;
  }
  result.foreground_px = count_foreground(frame);
  if (phase_ == ProcessingPhase::kGeneratingModel) {
    model_streak_ = result.foreground_px >= settings_.min_foreground_px ? model_streak_ + 1 : 0;
    if (model_streak_ >= settings_.model_frames) phase_ = ProcessingPhase::kTracking;
  }
  result.phase = phase_;
  result.valid = false;  // no tracker yet: no angles
}

std::size_t ForegroundCountProcessor::describe_model(std::span<char> out) const {
  if (phase_ != ProcessingPhase::kTracking || out.empty()) return 0;
  const int n = std::snprintf(out.data(), out.size(),
                              "# test processor: no body model\n"
                              "background_frames=%d\ndifference_threshold=%d\n"
                              "min_foreground_px=%u\n",
                              settings_.background_frames, settings_.difference_threshold,
                              settings_.min_foreground_px);
  return n < 0 ? 0 : std::min(out.size() - 1, static_cast<std::size_t>(n));
}

}  // namespace stridecam::device::testing
