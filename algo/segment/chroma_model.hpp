// The background's colour: each pixel's mean Cb and Cr and how far they may
// stray, beside the luma mixture. A runner whose shirt, skin or shorts match
// the wall in brightness seldom matches it in colour too; a shadow darkens
// the belt but keeps its colour. Chroma offsets from neutral (value - 128)
// are scaled by the frame's brightness gain, since light that dims a
// surface dims its colour offsets by the same ratio. Q6 fixed point (offset
// x 64, so a difference of two offsets fits 16 bits), so NEON handles eight
// pixels per instruction; a scalar twin gives the same bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"

namespace stridecam {

struct ChromaParams {
  std::int16_t gain_q7 = 128;     // the brightness gain applied to the offsets (Q7)
  std::int16_t rate_q15 = 273;    // means follow the scene at this rate
  std::int16_t limit_min_q6 = 0;  // the least a limit may be (Q6 of |dCb| + |dCr|)
};

struct ChromaRun {
  std::int16_t* mean_u;  // Q6 offsets from 128
  std::int16_t* mean_v;
  const std::int16_t* limit;  // Q6 of |dCb| + |dCr|
};

// Classifies `count` pixels: foreground[i] |= 0xFF where |dCb| + |dCr|
// exceeds max(limit, floor) (foreground by colour; what luma found stays);
// contrast[i] = min(255, (|dCb| + |dCr|) in half-levels). Means learn where
// the gate is open, and where it admits background and the pixel matched.
void classify_chroma_scalar(const std::uint8_t* u, const std::uint8_t* v, const std::uint8_t* gate,
                            const std::uint8_t* floor, const ChromaRun& model, std::size_t count,
                            const ChromaParams& params, std::uint8_t* foreground,
                            std::uint8_t* contrast);
void classify_chroma_neon(const std::uint8_t* u, const std::uint8_t* v, const std::uint8_t* gate,
                          const std::uint8_t* floor, const ChromaRun& model, std::size_t count,
                          const ChromaParams& params, std::uint8_t* foreground,
                          std::uint8_t* contrast);

class ChromaModel {
 public:
  // `min_limit`: the least |dCb| + |dCr| (levels) that is colour, not noise;
  // `match_sigmas`: a limit is this many of the learning's spread.
  Status configure(int width, int height, float min_limit, float match_sigmas,
                   float adaptation_frames);
  void begin_learning();
  void accumulate(const std::uint8_t* u, const std::uint8_t* v);  // dense planes
  void finish_learning();
  void learn_from_single_image(const std::uint8_t* u, const std::uint8_t* v);
  // `count` samples per plane back to back (as BackgroundModel's): medians
  // and 1.4826 x median absolute deviations.
  void learn_from_samples(std::span<const std::uint8_t> u, std::span<const std::uint8_t> v,
                          int count);
  bool learned() const { return learned_; }
  void forget() { learned_ = false; }
  void set_gain(float gain);
  // One row (or any run) starting at pixel `from`; the means learn at
  // `rate_multiplier` x the configured rate (a run visited that much less often).
  void classify(std::size_t from, std::size_t count, const std::uint8_t* u, const std::uint8_t* v,
                const std::uint8_t* gate, const std::uint8_t* floor, int rate_multiplier,
                std::uint8_t* foreground, std::uint8_t* contrast);

 private:
  ChromaParams params_;
  float match_sigmas_ = 2.5F;
  std::vector<std::int16_t> mean_u_, mean_v_, limit_;
  std::vector<std::uint32_t> sum_u_, sum_v_, sum_uu_, sum_vv_;
  int frames_ = 0;
  bool learned_ = false;
};

}  // namespace stridecam
