// Pixel counts of a predicted mask against truth, pooled over frames.
#pragma once

#include <cstdint>

#include "algo/core/image_view.hpp"

namespace stridecam::bench {

struct MaskScores {
  std::uint64_t tp = 0, fp = 0, fn = 0;
  std::uint64_t shadow = 0, shadow_as_runner = 0;  // truth shadow pixels, and those called runner
  int frames = 0;

  // `on_value`: the predicted mask's foreground value (MOG2 marks shadows 127,
  // which count as background); 0 means "any nonzero".
  void add(ConstGrayView predicted, ConstGrayView truth, std::uint8_t on_value = 0) {
    for (int y = 0; y < truth.height; ++y) {
      const std::uint8_t* p = predicted.row(y);
      const std::uint8_t* t = truth.row(y);
      for (int x = 0; x < truth.width; ++x) {
        const bool on = on_value ? p[x] == on_value : p[x] != 0;
        const bool truth_on = t[x] != 0;
        tp += on && truth_on;
        fp += on && !truth_on;
        fn += !on && truth_on;
      }
    }
    ++frames;
  }
  // The runner's cast shadow (truth, not runner) that the mask calls runner.
  void add_shadow(ConstGrayView predicted, ConstGrayView shadow_truth, ConstGrayView truth,
                  std::uint8_t on_value = 0) {
    for (int y = 0; y < truth.height; ++y) {
      const std::uint8_t* p = predicted.row(y);
      const std::uint8_t* s = shadow_truth.row(y);
      const std::uint8_t* t = truth.row(y);
      for (int x = 0; x < truth.width; ++x) {
        if (s[x] == 0 || t[x] != 0) continue;
        ++shadow;
        shadow_as_runner += on_value ? p[x] == on_value : p[x] != 0;
      }
    }
  }
  void merge(const MaskScores& o) {
    tp += o.tp;
    fp += o.fp;
    fn += o.fn;
    shadow += o.shadow;
    shadow_as_runner += o.shadow_as_runner;
    frames += o.frames;
  }
  // Percent of truth shadow pixels taken as runner; NaN without shadow truth.
  double shadow_pct() const {
    return shadow > 0 ? 100.0 * static_cast<double>(shadow_as_runner) / static_cast<double>(shadow)
                      : __builtin_nan("");
  }
  double f1() const {
    const double d = static_cast<double>(2 * tp + fp + fn);
    return d > 0 ? 2.0 * static_cast<double>(tp) / d : 0.0;
  }
  double precision() const {
    return tp + fp > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fp) : 0.0;
  }
  double recall() const {
    return tp + fn > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fn) : 0.0;
  }
  double iou() const {
    const double d = static_cast<double>(tp + fp + fn);
    return d > 0 ? static_cast<double>(tp) / d : 0.0;
  }
};

}  // namespace stridecam::bench
