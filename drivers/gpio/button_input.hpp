// The start/stop button as raw, undebounced level changes with their kernel
// timestamps. The debouncer (button_debouncer.hpp) turns them into presses.
#pragma once

#include <cstdint>

#include "algo/core/status.hpp"

namespace stridecam {

struct ButtonEdge {
  bool pressed = false;      // the level after the edge: true = button held down
  std::int64_t time_ns = 0;  // CLOCK_MONOTONIC (the MonotonicClock's time base)
};

class ButtonInput {
 public:
  virtual ~ButtonInput() = default;
  // Waits up to `timeout_ns` for the next edge. true with `edge` filled when
  // one came, false on timeout; an error when the line went away. Never throws.
  virtual Result<bool> wait_edge(std::int64_t timeout_ns, ButtonEdge& edge) = 0;
  // The line's level now (true = pressed), read once at start-up.
  virtual Result<bool> read_pressed() = 0;
};

}  // namespace stridecam
