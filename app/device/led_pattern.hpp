// What the LED tells the runner, one pattern per device state, and the player
// that drives a LedOutput through it. A pattern is a fixed cycle of on/off
// steps; the player computes the level from the time since the pattern began,
// so a late update never drifts the rhythm.
#pragma once

#include <cstdint>

#include "drivers/gpio/led_output.hpp"

namespace stridecam {

enum class LedPattern : std::uint8_t {
  kOff,
  kIdle,        // a short blink every 2 s: powered, waiting for the button
  kLearning,    // 2 Hz even blink: keep the treadmill empty, wait
  kGenerating,  // 5 Hz blink: step on and stand/run in view
  kTracking,    // steady on
  kStopping,    // steady on with a short gap every 0.5 s: saving
  kError,       // three quick flashes, then a pause: needs attention
};

const char* led_pattern_name(LedPattern pattern);

// The level of `pattern` at `elapsed_ns` after it started.
bool led_level_at(LedPattern pattern, std::int64_t elapsed_ns);
// The first time after `elapsed_ns` at which the level changes (INT64_MAX: never).
std::int64_t led_next_change_ns(LedPattern pattern, std::int64_t elapsed_ns);

class LedPatternPlayer {
 public:
  explicit LedPatternPlayer(LedOutput& led) : led_(led) {}

  // Restarts the cycle only when the pattern actually changes.
  void set_pattern(LedPattern pattern, std::int64_t now_ns);
  // Writes the level due at now_ns; a failed write is counted, not fatal.
  void update(std::int64_t now_ns);
  // Absolute time of the next level change.
  std::int64_t next_change_ns(std::int64_t now_ns) const;

  LedPattern pattern() const { return pattern_; }
  std::uint64_t write_failures() const { return write_failures_; }

 private:
  LedOutput& led_;
  LedPattern pattern_ = LedPattern::kOff;
  std::int64_t started_ns_ = 0;
  bool has_level_ = false;
  bool level_ = false;
  std::uint64_t write_failures_ = 0;
};

}  // namespace stridecam
