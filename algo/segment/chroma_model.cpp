#include "algo/segment/chroma_model.hpp"

#include <algorithm>
#include <cmath>

#include "algo/core/check.hpp"
#include "algo/core/neon.hpp"
#include "algo/segment/background_model.hpp"

namespace stridecam {
namespace {

constexpr float kQ6 = 64.0F;

// vqrdmulhq_s16 for one lane.
inline std::int16_t rdmulh(std::int32_t a, std::int32_t b) {
  const std::int32_t r = (2 * a * b + (1 << 15)) >> 16;
  return static_cast<std::int16_t>(std::clamp(r, -32768, 32767));
}

// (c - 128) x gain, Q6: at most 128 x 255 / 2 in magnitude.
inline std::int16_t offset_q6(std::uint8_t c, std::int16_t gain_q7) {
  return static_cast<std::int16_t>(((c - 128) * gain_q7) >> 1);
}

int median_of(std::vector<int>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

void classify_chroma_scalar(const std::uint8_t* u, const std::uint8_t* v, const std::uint8_t* gate,
                            const std::uint8_t* floor, const ChromaRun& model, std::size_t count,
                            const ChromaParams& p, std::uint8_t* foreground,
                            std::uint8_t* contrast) {
  for (std::size_t i = 0; i < count; ++i) {
    const std::int16_t vu = offset_q6(u[i], p.gain_q7), vv = offset_q6(v[i], p.gain_q7);
    const int du = std::abs(vu - model.mean_u[i]), dv = std::abs(vv - model.mean_v[i]);
    const auto d = static_cast<std::int16_t>(std::min(du + dv, 32767));
    const std::int16_t limit =
        std::max({model.limit[i], static_cast<std::int16_t>(floor[i] << 5), p.limit_min_q6});
    const bool colour = d > limit;
    if (colour) foreground[i] = 0xFF;
    contrast[i] = static_cast<std::uint8_t>(std::min(255, d >> 5));
    const bool allowed = gate[i] > kGateIfBackground || (gate[i] > 0 && !colour);
    if (!allowed) continue;
    model.mean_u[i] =
        static_cast<std::int16_t>(model.mean_u[i] + rdmulh(vu - model.mean_u[i], p.rate_q15));
    model.mean_v[i] =
        static_cast<std::int16_t>(model.mean_v[i] + rdmulh(vv - model.mean_v[i], p.rate_q15));
  }
}

void classify_chroma_neon(const std::uint8_t* u, const std::uint8_t* v, const std::uint8_t* gate,
                          const std::uint8_t* floor, const ChromaRun& model, std::size_t count,
                          const ChromaParams& p, std::uint8_t* foreground, std::uint8_t* contrast) {
  const int16x8_t gain = vdupq_n_s16(p.gain_q7), neutral = vdupq_n_s16(128);
  const int16x8_t rate = vdupq_n_s16(p.rate_q15), limit_min = vdupq_n_s16(p.limit_min_q6);
  const int16x8_t zero = vdupq_n_s16(0), if_background = vdupq_n_s16(kGateIfBackground);
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const int16x8_t cu = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(vld1_u8(u + i))), neutral);
    const int16x8_t cv = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(vld1_u8(v + i))), neutral);
    const int16x8_t vu = vshrq_n_s16(vmulq_s16(cu, gain), 1);
    const int16x8_t vv = vshrq_n_s16(vmulq_s16(cv, gain), 1);
    const int16x8_t mu = vld1q_s16(model.mean_u + i), mv = vld1q_s16(model.mean_v + i);
    const int16x8_t d = vqaddq_s16(vabdq_s16(vu, mu), vabdq_s16(vv, mv));
    const int16x8_t floor_q6 = vreinterpretq_s16_u16(vshll_n_u8(vld1_u8(floor + i), 5));
    const int16x8_t limit = vmaxq_s16(vmaxq_s16(vld1q_s16(model.limit + i), floor_q6), limit_min);
    const uint16x8_t colour = vcgtq_s16(d, limit);
    const uint8x8_t fg = vld1_u8(foreground + i);
    vst1_u8(foreground + i, vorr_u8(fg, vmovn_u16(colour)));
    vst1_u8(contrast + i, vqshrn_n_u16(vreinterpretq_u16_s16(d), 5));
    const int16x8_t g = vreinterpretq_s16_u16(vmovl_u8(vld1_u8(gate + i)));
    const uint16x8_t allowed =
        vorrq_u16(vcgtq_s16(g, if_background), vbicq_u16(vcgtq_s16(g, zero), colour));
    const int16x8_t mu_n = vaddq_s16(mu, vqrdmulhq_s16(vsubq_s16(vu, mu), rate));
    const int16x8_t mv_n = vaddq_s16(mv, vqrdmulhq_s16(vsubq_s16(vv, mv), rate));
    vst1q_s16(model.mean_u + i, vbslq_s16(allowed, mu_n, mu));
    vst1q_s16(model.mean_v + i, vbslq_s16(allowed, mv_n, mv));
  }
  if (i < count) {
    const ChromaRun tail{model.mean_u + i, model.mean_v + i, model.limit + i};
    classify_chroma_scalar(u + i, v + i, gate + i, floor + i, tail, count - i, p, foreground + i,
                           contrast + i);
  }
}

Status ChromaModel::configure(int width, int height, float min_limit, float match_sigmas,
                              float adaptation_frames) {
  if (width <= 0 || height <= 0 || !(min_limit >= 0.0F) || !(match_sigmas > 0.0F) ||
      min_limit > 500.0F)
    return Status::error(StatusCode::kInvalidArgument, "bad chroma model configuration");
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  for (auto* plane : {&mean_u_, &mean_v_, &limit_})
    plane->assign(n, 0);
  for (auto* sums : {&sum_u_, &sum_v_, &sum_uu_, &sum_vv_})
    sums->assign(n, 0);
  match_sigmas_ = match_sigmas;
  params_.limit_min_q6 = static_cast<std::int16_t>(std::round(min_limit * kQ6));
  params_.rate_q15 = MixtureParams::rate_for_frames(adaptation_frames);
  params_.gain_q7 = 128;
  frames_ = 0;
  learned_ = false;
  return Status::ok();
}

void ChromaModel::begin_learning() {
  for (auto* sums : {&sum_u_, &sum_v_, &sum_uu_, &sum_vv_})
    std::fill(sums->begin(), sums->end(), 0U);
  frames_ = 0;
  learned_ = false;
}

void ChromaModel::accumulate(const std::uint8_t* u, const std::uint8_t* v) {
  for (std::size_t i = 0; i < sum_u_.size(); ++i) {
    sum_u_[i] += u[i];
    sum_v_[i] += v[i];
    sum_uu_[i] += static_cast<std::uint32_t>(u[i] * u[i]);
    sum_vv_[i] += static_cast<std::uint32_t>(v[i] * v[i]);
  }
  ++frames_;
}

void ChromaModel::finish_learning() {
  if (frames_ == 0) return;
  const auto n = static_cast<double>(frames_);
  for (std::size_t i = 0; i < sum_u_.size(); ++i) {
    const double mu = sum_u_[i] / n, mv = sum_v_[i] / n;
    const double su = std::sqrt(std::max(0.0, sum_uu_[i] / n - mu * mu));
    const double sv = std::sqrt(std::max(0.0, sum_vv_[i] / n - mv * mv));
    mean_u_[i] = static_cast<std::int16_t>(std::lround((mu - 128.0) * kQ6));
    mean_v_[i] = static_cast<std::int16_t>(std::lround((mv - 128.0) * kQ6));
    limit_[i] =
        static_cast<std::int16_t>(std::min(32767.0, std::round(match_sigmas_ * (su + sv) * kQ6)));
  }
  learned_ = true;
}

void ChromaModel::learn_from_single_image(const std::uint8_t* u, const std::uint8_t* v) {
  for (std::size_t i = 0; i < mean_u_.size(); ++i) {
    mean_u_[i] = static_cast<std::int16_t>((u[i] - 128) * 64);
    mean_v_[i] = static_cast<std::int16_t>((v[i] - 128) * 64);
    limit_[i] = 0;  // the floor decides
  }
  learned_ = true;
}

void ChromaModel::learn_from_samples(std::span<const std::uint8_t> u,
                                     std::span<const std::uint8_t> v, int count) {
  const std::size_t plane = mean_u_.size();
  STRIDECAM_CHECK(count >= 1 && u.size() >= plane * static_cast<std::size_t>(count) &&
                  v.size() >= plane * static_cast<std::size_t>(count));
  const auto n = static_cast<std::size_t>(count);
  std::vector<int> values(n), deviations(n);  // setup, not the per-frame path
  const auto robust = [&](std::span<const std::uint8_t> c, std::size_t i, int& spread) {
    for (std::size_t k = 0; k < n; ++k)
      values[k] = c[k * plane + i];
    const int median = median_of(values);
    for (std::size_t k = 0; k < n; ++k)
      deviations[k] = std::abs(values[k] - median) * 64;
    spread = median_of(deviations);
    return median;
  };
  for (std::size_t i = 0; i < plane; ++i) {
    int su = 0, sv = 0;
    mean_u_[i] = static_cast<std::int16_t>((robust(u, i, su) - 128) * 64);
    mean_v_[i] = static_cast<std::int16_t>((robust(v, i, sv) - 128) * 64);
    // At least twice the least limit, as the luma's: a clip drifts by a few
    // levels over its length, too slowly for the deviations' median to see.
    limit_[i] = static_cast<std::int16_t>(std::clamp(std::round(match_sigmas_ * 1.4826 * (su + sv)),
                                                     2.0 * params_.limit_min_q6, 32767.0));
  }
  learned_ = true;
}

void ChromaModel::set_gain(float gain) {
  params_.gain_q7 = static_cast<std::int16_t>(std::lround(std::clamp(gain, 0.5F, 1.99F) * 128.0F));
}

void ChromaModel::classify(std::size_t from, std::size_t count, const std::uint8_t* u,
                           const std::uint8_t* v, const std::uint8_t* gate,
                           const std::uint8_t* floor, int rate_multiplier, std::uint8_t* foreground,
                           std::uint8_t* contrast) {
  const ChromaRun run{mean_u_.data() + from, mean_v_.data() + from, limit_.data() + from};
  ChromaParams p = params_;
  p.rate_q15 =
      static_cast<std::int16_t>(std::min(16384, p.rate_q15 * std::max(1, rate_multiplier)));
  classify_chroma_neon(u, v, gate, floor, run, count, p, foreground, contrast);
}

}  // namespace stridecam
