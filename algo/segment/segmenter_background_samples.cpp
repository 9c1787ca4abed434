// The background of a clip without empty frames, from frames spread over it
// (Segmenter::add_background_sample, set_background_from_samples).
#include <algorithm>
#include <cstdlib>

#include "algo/segment/segmenter.hpp"

namespace stridecam {

Status Segmenter::add_background_sample(ConstYuvView frame) {
  STRIDECAM_RETURN_IF_ERROR(check_input(frame));
  const auto plane = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (background_samples_.size() != plane * kMaxBackgroundSamples) {
    background_samples_.assign(plane * kMaxBackgroundSamples, 0);             // once per session
    background_chroma_samples_.assign(2 * plane * kMaxBackgroundSamples, 0);  // u, then v
    samples_have_chroma_ = true;
    background_sample_count_ = 0;
    background_sample_stride_ = 1;
    background_frames_fed_ = 0;
  }
  const int fed = background_frames_fed_++;
  if (fed % background_sample_stride_ != 0) return Status::ok();
  if (background_sample_count_ == kMaxBackgroundSamples) {
    // Full: keep every other sample and from now on every other frame.
    for (int k = 0; k < kMaxBackgroundSamples / 2; ++k) {
      std::copy_n(background_samples_.begin() + static_cast<std::ptrdiff_t>(2 * k * plane), plane,
                  background_samples_.begin() + static_cast<std::ptrdiff_t>(k * plane));
      for (std::size_t c = 0; c < 2; ++c) {  // u, v
        const auto base = static_cast<std::ptrdiff_t>(c * plane * kMaxBackgroundSamples);
        std::copy_n(
            background_chroma_samples_.begin() + base + static_cast<std::ptrdiff_t>(2 * k * plane),
            plane,
            background_chroma_samples_.begin() + base + static_cast<std::ptrdiff_t>(k * plane));
      }
    }
    background_sample_count_ = kMaxBackgroundSamples / 2;
    background_sample_stride_ *= 2;
    if (fed % background_sample_stride_ != 0) return Status::ok();
  }
  reduce(frame);
  std::copy(
      model_input_.begin(), model_input_.end(),
      background_samples_.begin() +
          static_cast<std::ptrdiff_t>(plane * static_cast<std::size_t>(background_sample_count_)));
  samples_have_chroma_ = samples_have_chroma_ && frame_has_chroma_;
  if (frame_has_chroma_) {
    const std::size_t at = plane * static_cast<std::size_t>(background_sample_count_);
    std::copy(chroma_u_.begin(), chroma_u_.end(),
              background_chroma_samples_.begin() + static_cast<std::ptrdiff_t>(at));
    std::copy(chroma_v_.begin(), chroma_v_.end(),
              background_chroma_samples_.begin() +
                  static_cast<std::ptrdiff_t>(at + plane * kMaxBackgroundSamples));
  }
  ++background_sample_count_;
  return Status::ok();
}

// The sample nearest the learned background: the clip's emptiest frame.
std::size_t Segmenter::emptiest_background_sample() const {
  const auto plane = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  const auto mean = model_.mean0();
  std::size_t best = 0;
  long long best_distance = -1;
  for (int k = 0; k < background_sample_count_; ++k) {
    const std::uint8_t* sample = background_samples_.data() + plane * static_cast<std::size_t>(k);
    long long distance = 0;
    for (std::size_t i = 0; i < plane; ++i)
      distance += std::abs((int{sample[i]} << 7) - mean[i]);
    if (best_distance < 0 || distance < best_distance) {
      best_distance = distance;
      best = static_cast<std::size_t>(k);
    }
  }
  return best;
}

Status Segmenter::set_background_from_samples() {
  if (phase_ == SegmentationPhase::kUnconfigured) {
    return Status::error(StatusCode::kFailedPrecondition, "the segmenter is not configured");
  }
  if (background_sample_count_ == 0) {
    return Status::error(StatusCode::kFailedPrecondition,
                         "no frames were given to learn the background from");
  }
  const auto plane = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  model_.learn_from_samples(background_samples_, background_sample_count_);
  if (samples_have_chroma_) {
    const std::span<const std::uint8_t> all(background_chroma_samples_);
    chroma_.learn_from_samples(all.first(plane * kMaxBackgroundSamples),
                               all.subspan(plane * kMaxBackgroundSamples),
                               background_sample_count_);
  } else {
    chroma_.forget();
  }
  take_brightness_reference();
  refresh_background_edges(0, height_);
  measure_scene_slope();
  // The texture threshold from the noise of the emptiest sample.
  const std::size_t emptiest = emptiest_background_sample();
  std::copy_n(background_samples_.begin() + static_cast<std::ptrdiff_t>(plane * emptiest), plane,
              model_input_.begin());
  calibrate_texture_threshold(true);
  background_samples_.clear();
  background_samples_.shrink_to_fit();
  background_chroma_samples_.clear();
  background_chroma_samples_.shrink_to_fit();
  background_sample_count_ = 0;
  start_tracking_on_given_background();
  return Status::ok();
}

}  // namespace stridecam
