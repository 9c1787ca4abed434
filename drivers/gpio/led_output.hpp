// The status LED: one line, on or off. Patterns are played by LedPatternPlayer.
#pragma once

#include "algo/core/status.hpp"

namespace stridecam {

class LedOutput {
 public:
  virtual ~LedOutput() = default;
  virtual Status set(bool on) = 0;
};

}  // namespace stridecam
