#include "algo/segment/segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "algo/segment/segmenter_stages.hpp"

namespace stridecam {
using namespace segmenter_detail;  // NOLINT(google-build-using-namespace)
namespace {

int fraction_of(float fraction, int size) {
  return static_cast<int>(std::lround(std::clamp(fraction, 0.0F, 1.0F) * static_cast<float>(size)));
}

}  // namespace

BitMaskView Segmenter::bits(std::vector<std::uint64_t>& storage) const {
  return {storage.data(), width_, height_, words_per_row_};
}

GrayView Segmenter::plane(std::vector<std::uint8_t>& storage) const {
  return {storage.data(), width_, height_, width_};
}

Status Segmenter::configure(const SegmenterConfig& config, int input_width, int input_height) {
  phase_ = SegmentationPhase::kUnconfigured;
  if (input_width < 8 || input_height < 8 || input_width > 8192 || input_height > 8192) {
    return Status::error(StatusCode::kInvalidArgument,
                         "input size %dx%d is outside 8..8192 pixels per side", input_width,
                         input_height);
  }
  if (config.processing_width < 8 || config.processing_height < 0 || config.learning_frames < 0 ||
      !(config.frame_rate_hz > 0.0F) || config.learning_s < 0.0F) {
    return Status::error(StatusCode::kInvalidArgument,
                         "processing width must be >= 8, frame rate > 0, learning time >= 0");
  }
  config_ = config;
  learning_frames_ =
      config.learning_frames > 0
          ? config.learning_frames
          : std::max(1, static_cast<int>(std::lround(config.learning_s * config.frame_rate_hz)));
  input_width_ = input_width;
  input_height_ = input_height;
  processing_size_for(input_width, input_height, config.processing_width, config.processing_height,
                      width_, height_);
  STRIDECAM_RETURN_IF_ERROR(downsampler_.configure(input_width, input_height, width_, height_));
  STRIDECAM_RETURN_IF_ERROR(model_.configure(config, width_, height_));
  STRIDECAM_RETURN_IF_ERROR(labeller_.configure(width_, height_));
  // Contrast units are half-levels.
  const auto cap = [](float levels) {
    return static_cast<int>(std::clamp(std::lround(2.0F * levels), 0L, 255L));
  };
  STRIDECAM_RETURN_IF_ERROR(noise_.configure(width_, height_, config_.noise_floor_per_level, 0,
                                             cap(config.noise_floor_max_luma),
                                             config.frame_rate_hz));
  floor_row_.assign(static_cast<std::size_t>(width_), 0);
  for (auto* column : {&core_top_, &core_bottom_, &part_top_, &part_bottom_})
    column->assign(static_cast<std::size_t>(width_), 0);
  for (auto* row : {&bridge_left_, &bridge_right_})
    row->assign(static_cast<std::size_t>(height_), 0);
  STRIDECAM_RETURN_IF_ERROR(chroma_downsampler_.configure(
      (input_width + 1) / 2, (input_height + 1) / 2, width_, height_, true));
  STRIDECAM_RETURN_IF_ERROR(chroma_.configure(width_, height_, config_.chroma_min_limit,
                                              config.chroma_match_sigmas,
                                              config.adaptation_time_s * config.frame_rate_hz));
  STRIDECAM_RETURN_IF_ERROR(
      chroma_noise_.configure(width_, height_, config_.chroma_noise_floor_per_level, 0,
                              cap(config.chroma_noise_floor_max), config.frame_rate_hz));
  STRIDECAM_RETURN_IF_ERROR(scene_slope_finder_.configure(width_, height_));
  scene_slope_.reset();
  words_per_row_ = BitMaskView::words_per_row_for(width_);
  const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  smooth_rows_.assign(static_cast<std::size_t>(width_), 0);
  frame_edges_.assign(static_cast<std::size_t>(width_), 0);
  cue_row_.assign(static_cast<std::size_t>(width_), 0);
  zero_row_.assign(static_cast<std::size_t>(width_), 0);
  rim_scratch_.assign(4 * static_cast<std::size_t>(width_) + 4, 0);
  for (auto* p : {&luma_, &model_input_, &previous_luma_, &raw_, &silhouette_, &contrast_,
                  &background_luma_, &background_edges_, &brighter_, &chroma_u_, &chroma_v_,
                  &chroma_contrast_, &colour_foreground_}) {
    p->assign(pixels, 0);
  }
  gate_.assign(pixels, kGateOpen);
  reference_.assign(
      static_cast<std::size_t>((width_ + kBrightnessGridStep - 1) / kBrightnessGridStep) *
          static_cast<std::size_t>((height_ + kBrightnessGridStep - 1) / kBrightnessGridStep),
      0);
  for (auto* v : {&fit_value_, &fit_residual_, &fit_scratch_})
    v->assign(reference_.size(), 0.0F);
  for (auto* v : {&fit_reference_, &fit_keep_})
    v->assign(reference_.size(), 0);
  const std::size_t words = BitMaskView::words_for(width_, height_);
  for (auto* p : {&raw_bits_, &clean_bits_, &silhouette_bits_, &scratch_bits_}) {
    p->assign(words, 0);
  }
  frame_box_ = {0, 0, width_, height_};
  const RoiFractions& r = config.roi;
  configured_roi_ = PixelBox{fraction_of(r.left, width_), fraction_of(r.top, height_),
                             fraction_of(r.right, width_), fraction_of(r.bottom, height_)}
                        .clipped(frame_box_);
  if (configured_roi_.empty()) {
    return Status::error(StatusCode::kInvalidArgument, "the region of interest is empty");
  }
  min_runner_area_px_ =
      std::max(1, static_cast<int>(config.min_runner_area_fraction * static_cast<float>(pixels)));
  restart_learning();
  return Status::ok();
}

void Segmenter::restart_learning() {
  if (width_ == 0) return;
  model_.begin_learning();
  noise_.reset();
  keep_out_count_ = 0;
  chroma_.begin_learning();
  chroma_noise_.reset();
  chroma_learning_frames_ = 0;
  samples_have_chroma_ = true;
  background_samples_.clear();
  background_sample_count_ = 0;
  learning_seen_ = 0;
  moving_frames_ = 0;
  first_moving_frame_ = -1;
  frame_index_ = 0;
  std::fill(gate_.begin(), gate_.end(), kGateOpen);
  runner_found_ = false;
  frames_since_runner_ = 1 << 20;
  zone_valid_ = false;
  clear_outputs();
  phase_ = SegmentationPhase::kLearning;
}

Status Segmenter::check_input(ConstYuvView frame) const {
  if (phase_ == SegmentationPhase::kUnconfigured) {
    return Status::error(StatusCode::kFailedPrecondition, "the segmenter is not configured");
  }
  const ConstGrayView& luma = frame.y;
  if (luma.empty()) return Status::error(StatusCode::kInvalidArgument, "empty luma frame");
  if (!luma.same_size(input_width_, input_height_) || luma.stride < luma.width) {
    return Status::error(StatusCode::kInvalidArgument,
                         "luma frame is %dx%d (stride %td), configured for %dx%d", luma.width,
                         luma.height, luma.stride, input_width_, input_height_);
  }
  if (frame.u.empty() != frame.v.empty()) {
    return Status::error(StatusCode::kInvalidArgument, "a frame has one chroma plane, not two");
  }
  const int chroma_width = (input_width_ + 1) / 2, chroma_height = (input_height_ + 1) / 2;
  for (const ConstGrayView& c : {frame.u, frame.v}) {
    if (!c.empty() && (!c.same_size(chroma_width, chroma_height) || c.stride < c.width)) {
      return Status::error(StatusCode::kInvalidArgument,
                           "a chroma plane is %dx%d (stride %td), 4:2:0 of %dx%d is %dx%d", c.width,
                           c.height, c.stride, input_width_, input_height_, chroma_width,
                           chroma_height);
    }
  }
  return Status::ok();
}

Status Segmenter::set_background(ConstYuvView frame) {
  STRIDECAM_RETURN_IF_ERROR(check_input(frame));
  reduce(frame);
  model_.learn_from_single_image(plane(model_input_));
  if (frame_has_chroma_) {
    chroma_.learn_from_single_image(chroma_u_.data(), chroma_v_.data());
  } else {
    chroma_.forget();
  }
  take_brightness_reference();
  refresh_background_edges(0, height_);
  measure_scene_slope();
  calibrate_texture_threshold(false);  // one image says nothing about noise
  start_tracking_on_given_background();
  return Status::ok();
}

void Segmenter::start_tracking_on_given_background() {
  noise_.reset();
  keep_out_count_ = 0;
  chroma_noise_.reset();
  std::fill(gate_.begin(), gate_.end(), kGateOpen);
  runner_found_ = false;
  frames_since_runner_ = 1 << 20;
  zone_valid_ = false;
  clear_outputs();
  phase_ = SegmentationPhase::kTracking;
}

Result<SegmentationFrame> Segmenter::process(ConstYuvView frame) {
  STRIDECAM_RETURN_IF_ERROR(check_input(frame));
  if (phase_ == SegmentationPhase::kNoEmptyBackground) {
    return Status::error(StatusCode::kFailedPrecondition,
                         "the runner was in view from the first frame, so there is no empty "
                         "background to learn");
  }
  reduce(frame);
  if (phase_ == SegmentationPhase::kLearning) {
    learn(plane(model_input_));
    if (phase_ == SegmentationPhase::kNoEmptyBackground) {
      return Status::error(StatusCode::kFailedPrecondition,
                           "someone moved in view during %d of %d learning frames: no empty "
                           "background; start with the treadmill empty",
                           moving_frames_, learning_seen_);
    }
  } else {
    track();
  }
  ++frame_index_;
  return make_frame();
}

void Segmenter::reduce(ConstYuvView frame) {
  downsampler_.run(frame.y, plane(luma_));
  frame_has_chroma_ = config_.use_chroma && frame.has_chroma();
  if (frame_has_chroma_) {
    chroma_downsampler_.run(frame.u, plane(chroma_u_));
    chroma_downsampler_.run(frame.v, plane(chroma_v_));
  }
  if (!config_.smooth_input) {
    std::copy(luma_.begin(), luma_.end(), model_input_.begin());
    return;
  }
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = luma_.data() + std::ptrdiff_t{y} * width_;
    const std::uint8_t* above = y > 0 ? row - width_ : row;
    const std::uint8_t* below = y + 1 < height_ ? row + width_ : row;
    smooth_row_neon(above, row, below, width_, smooth_rows_.data(),
                    model_input_.data() + std::ptrdiff_t{y} * width_);
  }
}

void Segmenter::learn(ConstGrayView small) {
  if (learning_seen_ > 0) {
    // Light that changes from one frame to the next (mains flicker at 240
    // fps: 7 % of it changed a bright wall by 27 levels) moves every pixel by
    // one ratio, which is taken out first: nobody moved.
    std::uint64_t now = 0, before = 0;
    for (std::size_t i = 0; i < luma_.size(); ++i) {
      now += luma_[i];
      before += previous_luma_[i];
    }
    const std::uint64_t gain_q16 = before > 0 ? (now << 16) / before : std::uint64_t{1} << 16;
    int moving = 0;
    for (std::size_t i = 0; i < luma_.size(); ++i) {
      const auto expected = static_cast<int>((previous_luma_[i] * gain_q16 + 32768) >> 16);
      moving += std::abs(luma_[i] - expected) > config_.presence_change_luma;
    }
    const auto limit = config_.presence_moving_pixels_fraction * static_cast<float>(luma_.size());
    if (static_cast<float>(moving) > limit) {
      if (first_moving_frame_ < 0) first_moving_frame_ = learning_seen_;
      ++moving_frames_;
    }
  }
  std::copy(luma_.begin(), luma_.end(), previous_luma_.begin());
  model_.accumulate(small);
  if (frame_has_chroma_) {
    chroma_.accumulate(chroma_u_.data(), chroma_v_.data());
    ++chroma_learning_frames_;
  }
  ++learning_seen_;
  if (learning_seen_ < learning_frames_) return;
  const float pairs = static_cast<float>(std::max(1, learning_seen_ - 1));
  if (learning_seen_ > 1 &&
      static_cast<float>(moving_frames_) > config_.presence_moving_frames_fraction * pairs) {
    phase_ = SegmentationPhase::kNoEmptyBackground;
    return;
  }
  model_.finish_learning();
  // Colour only when every learning frame had it.
  if (chroma_learning_frames_ == learning_seen_) {
    chroma_.finish_learning();
  } else {
    chroma_.forget();
  }
  take_brightness_reference();
  refresh_background_edges(0, height_);
  measure_scene_slope();
  calibrate_texture_threshold(true);  // model_input_ still holds the last learning frame
  phase_ = SegmentationPhase::kTracking;
}

void Segmenter::clear_outputs() {
  std::fill(raw_.begin(), raw_.end(), 0);
  std::fill(gate_.begin(), gate_.end(), kGateOpen);
  drawn_box_ = gated_box_ = {};
  std::fill(silhouette_.begin(), silhouette_.end(), 0);
  std::fill(silhouette_bits_.begin(), silhouette_bits_.end(), 0U);
  runner_area_px_ = 0;
  runner_box_ = core_box_ = {};
  search_box_ = configured_roi_;
  shadow_rim_begin_ = shadow_row_begin_ = shadow_row_end_ = 0;
}

SegmentationFrame Segmenter::make_frame() {
  SegmentationFrame f;
  f.phase = phase_;
  f.frame_index = frame_index_ - 1;
  f.runner_found = phase_ == SegmentationPhase::kTracking && runner_found_;
  f.runner_area_px = f.runner_found ? runner_area_px_ : 0;
  f.runner_box = f.runner_found ? runner_box_ : PixelBox{};
  f.search_box = search_box_;
  f.brightness_gain = gain_;
  f.brightness_offset = offset_;
  f.luma = plane(luma_);
  if (frame_has_chroma_) {
    f.chroma_u = plane(chroma_u_);
    f.chroma_v = plane(chroma_v_);
  }
  f.raw_foreground = plane(raw_);
  f.silhouette = plane(silhouette_);
  f.silhouette_bits = bits(silhouette_bits_);
  return f;
}

}  // namespace stridecam
