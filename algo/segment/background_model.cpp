#include "algo/segment/background_model.hpp"

#include <algorithm>
#include <cmath>

#include "algo/core/check.hpp"

namespace stridecam {
namespace {

constexpr float kQ7 = 128.0F;
constexpr float kQ15 = 32768.0F;

std::int16_t to_q(float value, float scale) {
  const float scaled = std::round(value * scale);
  if (!(scaled > 0.0F)) return 0;
  return static_cast<std::int16_t>(std::min(scaled, 32767.0F));
}

}  // namespace

MixtureParams MixtureParams::from(const SegmenterConfig& c) {
  MixtureParams p;
  p.rate_q15 = rate_for_frames(c.adaptation_time_s * c.frame_rate_hz);
  p.weight_rate_q15 = rate_for_frames(c.absorption_time_s * c.frame_rate_hz);
  const float k = std::clamp(c.match_sigmas, 0.5F, 6.0F);
  p.limit_min_q7 = std::max<std::int16_t>(1, to_q(k * c.min_sigma_luma, kQ7));
  p.limit_max_q7 = std::max(p.limit_min_q7, to_q(k * c.max_sigma_luma, kQ7));
  p.limit_new_q7 =
      std::clamp(to_q(k * c.new_component_sigma_luma, kQ7), p.limit_min_q7, p.limit_max_q7);
  p.spread_gain_q15 = to_q(k * std::sqrt(3.14159265F / 2.0F) / 8.0F, kQ15);
  p.weight_new_q15 = to_q(std::clamp(c.new_component_weight, 0.0F, 0.5F), kQ15);
  p.weight_background_q15 = to_q(std::clamp(c.secondary_background_weight, 0.0F, 1.0F), kQ15);
  p.shadow_min_q15 = to_q(std::clamp(c.shadow_ratio_min, 0.0F, 1.0F), kQ15);
  p.shadow_max_q15 = to_q(std::clamp(c.shadow_ratio_max, 0.0F, 1.0F), kQ15);
  p.shadow_rim_min_q15 = to_q(std::clamp(c.shadow_rim_ratio_min, 0.0F, 1.0F), kQ15);
  return p;
}

std::int16_t MixtureParams::rate_for_frames(float frames) {
  if (!(frames > 2.0F)) return 16384;  // the fastest meaningful rate: halfway each frame
  return static_cast<std::int16_t>(std::clamp(std::lround(kQ15 / frames), 1L, 16384L));
}

Status BackgroundModel::configure(const SegmenterConfig& config, int width, int height) {
  if (width <= 0 || height <= 0 || width > 4096 || height > 4096) {
    return Status::error(StatusCode::kInvalidArgument,
                         "background model size %dx%d is outside 1..4096", width, height);
  }
  if (!(config.match_sigmas > 0.0F) || !(config.min_sigma_luma > 0.0F) ||
      !(config.frame_rate_hz > 0.0F)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "match_sigmas, min_sigma_luma and frame_rate_hz must be positive");
  }
  params_ = MixtureParams::from(config);
  match_sigmas_ = std::clamp(config.match_sigmas, 0.5F, 6.0F);
  width_ = width;
  height_ = height;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  for (auto* plane : {&mean0_, &limit0_, &mean1_, &limit1_, &weight1_})
    plane->assign(n, 0);
  sum_.assign(n, 0);
  sum_sq_.assign(n, 0);
  learned_frames_ = 0;
  return Status::ok();
}

void BackgroundModel::begin_learning() {
  std::fill(sum_.begin(), sum_.end(), 0U);
  std::fill(sum_sq_.begin(), sum_sq_.end(), 0U);
  learned_frames_ = 0;
}

void BackgroundModel::accumulate(ConstGrayView luma) {
  STRIDECAM_CHECK(luma.same_size(width_, height_));
  // 255^2 per frame: 65536 frames before a u32 sum of squares could overflow.
  STRIDECAM_CHECK(learned_frames_ < 65535);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = luma.row(y);
    std::uint32_t* sum = sum_.data() + static_cast<std::size_t>(y) * width_;
    std::uint32_t* sum_sq = sum_sq_.data() + static_cast<std::size_t>(y) * width_;
    for (int x = 0; x < width_; ++x) {
      sum[x] += src[x];
      sum_sq[x] += std::uint32_t{src[x]} * src[x];
    }
  }
  ++learned_frames_;
}

void BackgroundModel::finish_learning() {
  STRIDECAM_CHECK(learned_frames_ > 0);
  const auto n = static_cast<double>(learned_frames_);
  for (std::size_t i = 0; i < mean0_.size(); ++i) {
    const double mean = static_cast<double>(sum_[i]) / n;
    const double var = std::max(0.0, static_cast<double>(sum_sq_[i]) / n - mean * mean);
    mean0_[i] = static_cast<std::int16_t>(std::lround(mean * kQ7));
    const double limit = match_sigmas_ * std::sqrt(var) * kQ7;
    limit0_[i] = static_cast<std::int16_t>(
        std::clamp<double>(std::round(limit), params_.limit_min_q7, params_.limit_max_q7));
    mean1_[i] = mean0_[i];
    limit1_[i] = params_.limit_new_q7;
    weight1_[i] = 0;
  }
}

void BackgroundModel::learn_from_single_image(ConstGrayView luma) {
  STRIDECAM_CHECK(luma.same_size(width_, height_));
  // One image says nothing about noise: assume 1.5 times the floor.
  const auto limit =
      static_cast<std::int16_t>(std::min<int>(params_.limit_min_q7 * 3 / 2, params_.limit_max_q7));
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = luma.row(y);
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
      mean0_[i] = static_cast<std::int16_t>(src[x] << 7);
      limit0_[i] = limit;
      mean1_[i] = mean0_[i];
      limit1_[i] = params_.limit_new_q7;
      weight1_[i] = 0;
    }
  }
  learned_frames_ = 1;
}

namespace {

// The median of `v` (the mean of the two middle values when the count is
// even); reorders `v`.
int median_of(std::span<int> v) {
  const std::size_t half = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half), v.end());
  const int upper = v[half];
  if (v.size() % 2 == 1) return upper;
  const int lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half));
  return (lower + upper + 1) / 2;
}

}  // namespace

void BackgroundModel::learn_from_samples(std::span<const std::uint8_t> samples, int count) {
  const auto plane = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  STRIDECAM_CHECK(count >= 1 && samples.size() >= plane * static_cast<std::size_t>(count));
  const auto n = static_cast<std::size_t>(count);
  std::vector<int> values(n), deviations(n);  // Q7 luma; setup, not the per-frame path
  // The floor is twice the noise floor: a compressed clip drifts by a few
  // levels over its length, too slowly for the deviations' median to see.
  const int floor = std::min<int>(params_.limit_min_q7 * 2, params_.limit_max_q7);
  const double limit_per_mad = match_sigmas_ * 1.4826;
  for (std::size_t i = 0; i < plane; ++i) {
    for (std::size_t k = 0; k < n; ++k)
      values[k] = samples[k * plane + i] << 7;
    const int median = median_of(values);
    for (std::size_t k = 0; k < n; ++k)
      deviations[k] = std::abs(values[k] - median);
    const auto limit = static_cast<int>(std::lround(limit_per_mad * median_of(deviations)));
    mean0_[i] = static_cast<std::int16_t>(median);
    limit0_[i] = static_cast<std::int16_t>(std::clamp<int>(limit, floor, params_.limit_max_q7));
    mean1_[i] = mean0_[i];
    limit1_[i] = params_.limit_new_q7;
    weight1_[i] = 0;
  }
  learned_frames_ = count;
}

void BackgroundModel::set_input_transform(float gain, float offset) {
  params_.gain_half_q15 = to_q(std::clamp(gain, 0.5F, 1.99F) / 2.0F, kQ15);
  params_.offset_q7 =
      static_cast<std::int16_t>(std::lround(std::clamp(offset, -64.0F, 64.0F) * 128.0F));
}

void BackgroundModel::classify_and_update(const std::uint8_t* luma, const std::uint8_t* gate,
                                          std::uint8_t* foreground, std::uint8_t* contrast,
                                          ShadowRows shadow) {
  const int y1 = std::clamp(shadow.end, 0, height_);
  const int y0 = std::clamp(shadow.begin, 0, y1);
  const int rim = std::clamp(shadow.rim_begin, 0, y0);
  const std::size_t bands[5] = {0, static_cast<std::size_t>(rim) * width_,
                                static_cast<std::size_t>(y0) * width_,
                                static_cast<std::size_t>(y1) * width_, mean0_.size()};
  MixtureParams rim_params = params_;
  rim_params.shadow_min_q15 = std::max(params_.shadow_min_q15, params_.shadow_rim_min_q15);
  MixtureRun all = run();
  for (int b = 0; b < 4; ++b) {
    const std::size_t from = bands[b], count = bands[b + 1] - bands[b];
    if (count == 0) continue;
    const MixtureRun part{all.mean0 + from, all.limit0 + from, all.mean1 + from, all.limit1 + from,
                          all.weight1 + from};
    classify_and_update_neon(luma + from, gate + from, part, count, b == 1 ? rim_params : params_,
                             b == 1 || b == 2, foreground + from, contrast + from);
  }
}

}  // namespace stridecam
