// Per-pixel adaptive background mixture (Stauffer-Grimson / KaewTraKulPong
// family) on the luma plane, in 16-bit fixed point so NEON runs eight pixels
// per instruction. Two Gaussians per pixel: component 0 is the dominant one
// (always background), component 1 is background only when heavy enough.
//
// Two things differ from the textbook model, both for the treadmill:
//  - a learning phase on the empty treadmill estimates mean and variance from
//    plain sums (exact, no warm-up bias), and
//  - the update is selective: a per-pixel gate says whether the pixel may
//    teach the model at all, or only when it already looks like background.
//    The segmenter closes the gate over the runner, so a runner who stays on
//    the same pixels for minutes is never absorbed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/segment/segmenter_config.hpp"

namespace stridecam {

// Gate values, one byte per pixel, set by the segmenter from the runner's
// silhouette of the previous frame.
inline constexpr std::uint8_t kGateFrozen = 0x00;        // the runner: never update
inline constexpr std::uint8_t kGateIfBackground = 0x0F;  // update only where it matches background
inline constexpr std::uint8_t kGateOpen = 0xFF;          // normal adaptive update

// Fixed-point parameters of the kernel. Everything is signed 16-bit so one
// NEON multiply (vqrdmulhq_s16, SSSE3 pmulhrsw on hosts) applies a rate:
// means are Q7 luma (luma * 128); a component's "limit" is its match
// distance k * sigma, also Q7 luma; the weight of component 1 is Q15
// (component 0 has the rest); rates and ratios are Q15.
struct MixtureParams {
  std::int16_t rate_q15 = 273;        // means and limits: 32768 / time constant in frames
  std::int16_t weight_rate_q15 = 68;  // component weights
  std::int16_t limit_min_q7 = 768;    // k * min sigma
  std::int16_t limit_max_q7 = 5760;   // k * max sigma
  std::int16_t limit_new_q7 = 3840;   // k * sigma of a new component
  // A limit follows k * sqrt(pi / 2) * |d| (the mean absolute deviation of a
  // Gaussian is sigma * sqrt(2 / pi)); this is that factor / 8 in Q15.
  std::int16_t spread_gain_q15 = 15401;
  std::int16_t weight_new_q15 = 1638;
  std::int16_t weight_background_q15 = 9830;
  std::int16_t shadow_min_q15 = 18022;  // ratio
  std::int16_t shadow_max_q15 = 29491;
  std::int16_t shadow_rim_min_q15 = 27853;  // the rim rows' minimum ratio (ShadowRows)
  std::int16_t gain_half_q15 = 16384;       // brightness gain applied to the input, / 2
  std::int16_t offset_q7 = 0;               // ... then this offset (Q7 luma)

  static MixtureParams from(const SegmenterConfig& config);
  // The Q15 rate whose time constant is `frames` (at least 1 frame).
  static std::int16_t rate_for_frames(float frames);
};

// Where the luma-ratio shadow test runs: rows [begin, end) with the full
// ratio range, and the rim rows [rim_begin, begin) above them with the
// rim's minimum ratio.
struct ShadowRows {
  int rim_begin = 0;
  int begin = 0;
  int end = 0;
};

// Pointers into the model planes for one run of pixels.
struct MixtureRun {
  std::int16_t* mean0;
  std::int16_t* limit0;
  std::int16_t* mean1;
  std::int16_t* limit1;
  std::int16_t* weight1;
};

// Classifies `count` pixels (0xFF = foreground, 0 = background or shadow) and
// updates their mixtures as their gate allows. `shadows` enables the
// luma-ratio shadow test. `contrast` gets each pixel's distance from the
// dominant component, min(255, |luma - mean0|) in half-luma steps (before
// the update). The vector path handles any count (a scalar tail finishes
// it); both give bit-identical results.
void classify_and_update_scalar(const std::uint8_t* luma, const std::uint8_t* gate,
                                const MixtureRun& model, std::size_t count,
                                const MixtureParams& params, bool shadows, std::uint8_t* foreground,
                                std::uint8_t* contrast);
void classify_and_update_neon(const std::uint8_t* luma, const std::uint8_t* gate,
                              const MixtureRun& model, std::size_t count,
                              const MixtureParams& params, bool shadows, std::uint8_t* foreground,
                              std::uint8_t* contrast);

class BackgroundModel {
 public:
  // Sizes every plane; the only place this class allocates.
  Status configure(const SegmenterConfig& config, int width, int height);

  // Learning phase: feed empty-treadmill frames, then finish.
  void begin_learning();
  void accumulate(ConstGrayView luma);  // same size as configured (checked by the caller)
  int learned_frames() const { return learned_frames_; }
  void finish_learning();
  // The remedy when no empty frames exist: one known background image.
  void learn_from_single_image(ConstGrayView luma);
  // The remedy for a clip that shows a runner passing by in every frame:
  // `count` planes (width x height each, back to back) spread over the clip.
  // Each pixel's mean is their median, which a runner covering the pixel in
  // fewer than half of them leaves at the background; its limit is k x
  // 1.4826 x their median absolute deviation (sigma of Gaussian noise), at
  // least twice the configured floor. Needs count >= 1 (checked).
  void learn_from_samples(std::span<const std::uint8_t> samples, int count);

  // Dense planes (stride == width): luma, gate, foreground and contrast (see
  // classify_and_update_neon). The shadow test runs on `shadow` rows only.
  void classify_and_update(const std::uint8_t* luma, const std::uint8_t* gate,
                           std::uint8_t* foreground, std::uint8_t* contrast, ShadowRows shadow);
  // The brightness transform the next classification applies to the input:
  // gain (0.5..2) x luma + offset (luma levels, +-64).
  void set_input_transform(float gain, float offset);
  const MixtureParams& params() const { return params_; }

  int width() const { return width_; }
  int height() const { return height_; }
  // Read access for tests and diagnostics (Q7 luma).
  std::span<const std::int16_t> mean0() const { return mean0_; }
  std::span<const std::int16_t> limit0() const { return limit0_; }
  std::span<const std::int16_t> mean1() const { return mean1_; }
  std::span<const std::int16_t> limit1() const { return limit1_; }
  std::span<const std::int16_t> weight1() const { return weight1_; }

 private:
  MixtureRun run() {
    return {mean0_.data(), limit0_.data(), mean1_.data(), limit1_.data(), weight1_.data()};
  }

  MixtureParams params_;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::int16_t> mean0_, limit0_, mean1_, limit1_, weight1_;
  float match_sigmas_ = 3.0F;
  std::vector<std::uint32_t> sum_, sum_sq_;  // learning accumulators
  int learned_frames_ = 0;
};

}  // namespace stridecam
