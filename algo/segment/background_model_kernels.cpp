// The mixture kernel: classification and gated update in one pass over the
// model, as a scalar path and a NEON path that must agree bit for bit. All
// arithmetic is signed 16-bit and every rate is one vqrdmulhq_s16, which
// SIMDe maps to SSSE3 pmulhrsw: the host build counts what the Pi runs.
#include <algorithm>

#include "algo/core/neon.hpp"
#include "algo/segment/background_model.hpp"

namespace stridecam {
namespace {

// vqrdmulhq_s16 for one lane: saturate((2 * a * b + 2^15) >> 16).
inline std::int16_t rdmulh(std::int32_t a, std::int32_t b) {
  const std::int32_t r = (2 * a * b + (1 << 15)) >> 16;
  return static_cast<std::int16_t>(std::clamp(r, -32768, 32767));
}

// The limit a distance pulls towards: k * sqrt(pi/2) * d, kept below 2^15.
inline std::int16_t limit_target(std::int16_t distance, std::int16_t spread_gain_q15) {
  return static_cast<std::int16_t>(std::min<int>(rdmulh(distance, spread_gain_q15), 4095) << 3);
}

// gain x luma + offset in Q7, at least 0 (the gain's product saturates first).
inline std::int16_t input_value(std::uint8_t luma, const MixtureParams& p) {
  const std::int16_t half = rdmulh(luma << 7, p.gain_half_q15);
  const int value = (std::min<int>(half, 16383) << 1) + p.offset_q7;
  return static_cast<std::int16_t>(std::clamp(value, 0, 32767));
}

template <bool kShadows>
void scalar_path(const std::uint8_t* luma, const std::uint8_t* gate, const MixtureRun& model,
                 std::size_t count, const MixtureParams& p, std::uint8_t* foreground,
                 std::uint8_t* contrast) {
  // What a saturated input (255) means now: a background brighter than that
  // is seen clipped (brighter light, a white poster), so means are compared
  // clipped to it.
  const std::int16_t clip = input_value(255, p);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int16_t value = input_value(luma[i], p);
    std::int16_t m0 = model.mean0[i], l0 = model.limit0[i];
    std::int16_t m1 = model.mean1[i], l1 = model.limit1[i], w1 = model.weight1[i];
    const auto d0 = static_cast<std::int16_t>(std::abs(value - std::min(m0, clip)));
    const auto d1 = static_cast<std::int16_t>(std::abs(value - std::min(m1, clip)));
    const bool match0 = d0 <= l0;
    const bool match1 = !match0 && d1 <= l1;
    const bool background = match0 || (match1 && w1 >= p.weight_background_q15);
    const bool shadow = kShadows && !background && value >= rdmulh(m0, p.shadow_min_q15) &&
                        value <= rdmulh(m0, p.shadow_max_q15);
    foreground[i] = (background || shadow) ? 0 : 0xFF;
    contrast[i] = static_cast<std::uint8_t>(std::min(255, d0 >> 6));

    const bool allowed = gate[i] > kGateIfBackground || (gate[i] > 0 && background);
    if (!allowed) continue;
    if (match0) {
      m0 = static_cast<std::int16_t>(m0 + rdmulh(value - m0, p.rate_q15));
      const int target = limit_target(d0, p.spread_gain_q15);
      l0 = std::clamp<std::int16_t>(static_cast<std::int16_t>(l0 + rdmulh(target - l0, p.rate_q15)),
                                    p.limit_min_q7, p.limit_max_q7);
    }
    if (match1) {
      m1 = static_cast<std::int16_t>(m1 + rdmulh(value - m1, p.rate_q15));
      const int target = limit_target(d1, p.spread_gain_q15);
      l1 = std::clamp<std::int16_t>(static_cast<std::int16_t>(l1 + rdmulh(target - l1, p.rate_q15)),
                                    p.limit_min_q7, p.limit_max_q7);
    }
    w1 = static_cast<std::int16_t>(w1 + rdmulh((match1 ? 32767 : 0) - w1, p.weight_rate_q15));
    if (!match0 && !match1) {  // nothing fits: the weaker component starts over here
      m1 = value;
      l1 = p.limit_new_q7;
      w1 = p.weight_new_q15;
    }
    if (w1 > 16384) {  // component 1 now dominates: keep the dominant one first
      std::swap(m0, m1);
      std::swap(l0, l1);
      w1 = static_cast<std::int16_t>(32767 - w1);
    }
    model.mean0[i] = m0;
    model.limit0[i] = l0;
    model.mean1[i] = m1;
    model.limit1[i] = l1;
    model.weight1[i] = w1;
  }
}

template <bool kShadows>
void vector_path(const std::uint8_t* luma, const std::uint8_t* gate, const MixtureRun& model,
                 std::size_t count, const MixtureParams& p, std::uint8_t* foreground,
                 std::uint8_t* contrast) {
  const int16x8_t rate = vdupq_n_s16(p.rate_q15), weight_rate = vdupq_n_s16(p.weight_rate_q15);
  const int16x8_t limit_min = vdupq_n_s16(p.limit_min_q7), limit_max = vdupq_n_s16(p.limit_max_q7);
  const int16x8_t limit_new = vdupq_n_s16(p.limit_new_q7),
                  weight_new = vdupq_n_s16(p.weight_new_q15);
  const int16x8_t spread_gain = vdupq_n_s16(p.spread_gain_q15);
  const int16x8_t weight_bg = vdupq_n_s16(p.weight_background_q15);
  const int16x8_t shadow_min = vdupq_n_s16(p.shadow_min_q15),
                  shadow_max = vdupq_n_s16(p.shadow_max_q15);
  const int16x8_t gain = vdupq_n_s16(p.gain_half_q15), offset = vdupq_n_s16(p.offset_q7);
  const int16x8_t half_cap = vdupq_n_s16(16383), target_cap = vdupq_n_s16(4095);
  const int16x8_t full = vdupq_n_s16(32767), half = vdupq_n_s16(16384);
  const int16x8_t zero = vdupq_n_s16(0), if_background = vdupq_n_s16(kGateIfBackground);
  const int16x8_t clip = vdupq_n_s16(input_value(255, p));
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const int16x8_t raw = vreinterpretq_s16_u16(vshll_n_u8(vld1_u8(luma + i), 7));
    const int16x8_t value = vmaxq_s16(
        vqaddq_s16(vshlq_n_s16(vminq_s16(vqrdmulhq_s16(raw, gain), half_cap), 1), offset), zero);
    const int16x8_t m0 = vld1q_s16(model.mean0 + i), l0 = vld1q_s16(model.limit0 + i);
    const int16x8_t m1 = vld1q_s16(model.mean1 + i), l1 = vld1q_s16(model.limit1 + i);
    const int16x8_t w1 = vld1q_s16(model.weight1 + i);
    const int16x8_t g = vreinterpretq_s16_u16(vmovl_u8(vld1_u8(gate + i)));
    const int16x8_t d0 = vabdq_s16(value, vminq_s16(m0, clip));
    const int16x8_t d1 = vabdq_s16(value, vminq_s16(m1, clip));
    const uint16x8_t match0 = vcleq_s16(d0, l0);
    const uint16x8_t match1 = vbicq_u16(vcleq_s16(d1, l1), match0);
    const uint16x8_t background = vorrq_u16(match0, vandq_u16(match1, vcgeq_s16(w1, weight_bg)));
    uint16x8_t not_foreground = background;
    if constexpr (kShadows) {
      const uint16x8_t shadow = vandq_u16(vcgeq_s16(value, vqrdmulhq_s16(m0, shadow_min)),
                                          vcleq_s16(value, vqrdmulhq_s16(m0, shadow_max)));
      not_foreground = vorrq_u16(background, shadow);
    }
    vst1_u8(foreground + i, vmovn_u16(vmvnq_u16(not_foreground)));
    vst1_u8(contrast + i, vqshrn_n_u16(vreinterpretq_u16_s16(d0), 6));

    const uint16x8_t allowed =
        vorrq_u16(vcgtq_s16(g, if_background), vandq_u16(vcgtq_s16(g, zero), background));
    // At most one component matches: update it once, then put it back.
    const int16x8_t mean = vbslq_s16(match0, m0, m1), limit = vbslq_s16(match0, l0, l1);
    const int16x8_t distance = vbslq_s16(match0, d0, d1);
    const int16x8_t mean_n = vaddq_s16(mean, vqrdmulhq_s16(vsubq_s16(value, mean), rate));
    const int16x8_t target =
        vshlq_n_s16(vminq_s16(vqrdmulhq_s16(distance, spread_gain), target_cap), 3);
    const int16x8_t limit_n = vminq_s16(
        vmaxq_s16(vaddq_s16(limit, vqrdmulhq_s16(vsubq_s16(target, limit), rate)), limit_min),
        limit_max);
    const int16x8_t m0n = vbslq_s16(match0, mean_n, m0), l0n = vbslq_s16(match0, limit_n, l0);
    const uint16x8_t none = vmvnq_u16(vorrq_u16(match0, match1));
    const int16x8_t m1n = vbslq_s16(match1, mean_n, vbslq_s16(none, value, m1));
    const int16x8_t l1n = vbslq_s16(match1, limit_n, vbslq_s16(none, limit_new, l1));
    const int16x8_t w_target = vandq_s16(vreinterpretq_s16_u16(match1), full);
    int16x8_t w1n = vaddq_s16(w1, vqrdmulhq_s16(vsubq_s16(w_target, w1), weight_rate));
    w1n = vbslq_s16(none, weight_new, w1n);
    const uint16x8_t swap = vandq_u16(vcgtq_s16(w1n, half), allowed);
    const uint16x8_t keep = vbicq_u16(allowed, swap);  // updated, not swapped
    // Old values where not allowed, updated where allowed, exchanged where 1 now dominates.
    vst1q_s16(model.mean0 + i, vbslq_s16(swap, m1n, vbslq_s16(keep, m0n, m0)));
    vst1q_s16(model.limit0 + i, vbslq_s16(swap, l1n, vbslq_s16(keep, l0n, l0)));
    vst1q_s16(model.mean1 + i, vbslq_s16(swap, m0n, vbslq_s16(keep, m1n, m1)));
    vst1q_s16(model.limit1 + i, vbslq_s16(swap, l0n, vbslq_s16(keep, l1n, l1)));
    vst1q_s16(model.weight1 + i, vbslq_s16(swap, vsubq_s16(full, w1n), vbslq_s16(keep, w1n, w1)));
  }
  if (i < count) {
    const MixtureRun tail{model.mean0 + i, model.limit0 + i, model.mean1 + i, model.limit1 + i,
                          model.weight1 + i};
    scalar_path<kShadows>(luma + i, gate + i, tail, count - i, p, foreground + i, contrast + i);
  }
}

}  // namespace

void classify_and_update_scalar(const std::uint8_t* luma, const std::uint8_t* gate,
                                const MixtureRun& model, std::size_t count,
                                const MixtureParams& params, bool shadows, std::uint8_t* foreground,
                                std::uint8_t* contrast) {
  if (shadows) {
    scalar_path<true>(luma, gate, model, count, params, foreground, contrast);
  } else {
    scalar_path<false>(luma, gate, model, count, params, foreground, contrast);
  }
}

void classify_and_update_neon(const std::uint8_t* luma, const std::uint8_t* gate,
                              const MixtureRun& model, std::size_t count,
                              const MixtureParams& params, bool shadows, std::uint8_t* foreground,
                              std::uint8_t* contrast) {
  if (shadows) {
    vector_path<true>(luma, gate, model, count, params, foreground, contrast);
  } else {
    vector_path<false>(luma, gate, model, count, params, foreground, contrast);
  }
}

}  // namespace stridecam
