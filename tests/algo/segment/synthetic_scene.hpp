// Small synthetic frames for the segmentation tests: a textured, noisy
// background, a "runner" (a bright upright body with two swinging legs) that
// can move or stay, a global brightness gain and a darkening shadow. The
// truth mask comes with every frame.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "algo/core/image_view.hpp"

namespace stridecam::testing {

struct SceneOptions {
  int width = 320;
  int height = 240;
  float noise_sigma = 2.0F;
  int runner_luma = 200;  // body brightness
  bool runner_visible = false;
  float runner_x = 160.0F;     // body centre
  float leg_phase_rad = 0.0F;  // legs swing with this phase
  float gain = 1.0F;           // whole-scene brightness, of the levels above:
  float black_level = 0.0F;    // (video luma starts at 16, a sensor has a black level)
  bool shadow = false;         // the runner's shadow on the floor
  // The runner's hips (rows 110 to 150 of 240) keep the background's value,
  // like loose shorts that match the wall: trunk and legs fall apart.
  bool hips_like_background = false;
};

class SyntheticScene {
 public:
  explicit SyntheticScene(int width, int height, std::uint32_t seed = 7)
      : width_(width), height_(height), rng_(seed) {
    texture_.resize(static_cast<std::size_t>(width * height));
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        // A smooth pattern from 40 to 120: textured but far below the runner.
        const double v = 80.0 + 25.0 * std::sin(x * 0.21) * std::cos(y * 0.13) +
                         15.0 * std::sin((x + 2 * y) * 0.05);
        texture_[static_cast<std::size_t>(y * width + x)] = static_cast<float>(v);
      }
    frame_.resize(texture_.size());
    truth_.resize(texture_.size());
  }

  // Replaces the background with a grey wall of `luma`: faint blotches
  // (+-4) and a fixed fine grain (sigma `grain`), like paint under a camera.
  // A runner of the same luma differs from it only by the grain it hides.
  void use_grey_wall(float luma, float grain) {
    std::normal_distribution<float> fine(0.0F, grain);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        texture_[static_cast<std::size_t>(y * width_ + x)] =
            luma +
            4.0F * std::sin(static_cast<float>(x) * 0.15F + 1.0F) *
                std::cos(static_cast<float>(y) * 0.11F) +
            fine(rng_);
  }

  // Renders one frame; returns the luma view (valid until the next call).
  GrayView render(const SceneOptions& o) {
    std::normal_distribution<float> noise(0.0F, o.noise_sigma);
    std::fill(truth_.begin(), truth_.end(), 0);
    const float s = static_cast<float>(height_) / 240.0F;  // scene scale
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * width_ + x);
        float v = texture_[i];
        const auto fx = static_cast<float>(x), fy = static_cast<float>(y);
        // The runner's shadow: a flat band on the floor around the feet.
        if (o.shadow && fy > 217 * s && fy < 229 * s && fx > o.runner_x - 50 * s &&
            fx < o.runner_x + 60 * s)
          v *= 0.7F;
        if (o.runner_visible && on_runner(o, fx, fy, s)) {
          if (!(o.hips_like_background && in_hips(fy, s))) v = static_cast<float>(o.runner_luma);
          truth_[i] = 255;
        }
        v = o.black_level + (v - o.black_level) * o.gain + noise(rng_);
        frame_[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
    return {frame_.data(), width_, height_, width_};
  }
  ConstGrayView truth() const { return {truth_.data(), width_, height_, width_}; }
  static bool in_hips(float y, float s) { return y >= 110 * s && y < 150 * s; }

 private:
  static bool on_runner(const SceneOptions& o, float x, float y, float s) {
    const float cx = o.runner_x;
    // Head, trunk, then two legs hinged at the hip that swing in antiphase.
    const float hx = x - cx, hy = y - 40 * s;
    if (hx * hx + hy * hy < 100 * s * s) return true;
    if (std::fabs(x - cx) < 12 * s && y > 50 * s && y < 130 * s) return true;
    for (const float sign : {1.0F, -1.0F}) {
      const float angle = 0.5F * std::sin(o.leg_phase_rad) * sign;
      const float dx = x - cx, dy = y - 130 * s;
      const float along = dx * std::sin(angle) + dy * std::cos(angle);
      const float across = dx * std::cos(angle) - dy * std::sin(angle);
      if (along > 0 && along < 90 * s && std::fabs(across) < 6 * s) return true;
    }
    return false;
  }

  int width_, height_;
  std::mt19937 rng_;
  std::vector<float> texture_;
  std::vector<std::uint8_t> frame_, truth_;
};

// F1 of a 0/nonzero mask against a truth mask.
inline double f1_score(ConstGrayView mask, ConstGrayView truth) {
  long tp = 0, fp = 0, fn = 0;
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x) {
      const bool m = mask.at(x, y) != 0, t = truth.at(x, y) != 0;
      tp += m && t;
      fp += m && !t;
      fn += !m && t;
    }
  return tp == 0 ? 0.0 : 2.0 * static_cast<double>(tp) / static_cast<double>(2 * tp + fp + fn);
}

}  // namespace stridecam::testing
