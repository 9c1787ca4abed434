// Pixel counts of a predicted mask against truth, pooled over frames.
#pragma once

#include <cstdint>

#include "algo/core/image_view.hpp"

namespace stridecam::bench {

struct MaskScores {
  std::uint64_t tp = 0, fp = 0, fn = 0;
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
