// Turns raw button edges into gestures. A level counts only once it has held
// for `debounce_ns` with no further edge (contact bounce and noise are edges
// closer together than that). A press released before `long_press_ns` is a
// kShortPress, reported at the release; a press held `long_press_ns` is one
// kLongPress, reported while still held, and its release reports nothing.
// Pure logic on timestamps: no clock, no threads, no allocation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "drivers/gpio/button_input.hpp"

namespace stridecam {

enum class ButtonGesture : std::uint8_t { kShortPress, kLongPress };

struct DebounceSettings {
  std::int64_t debounce_ns = 30'000'000;       // 30 ms: tactile switches bounce < 10 ms
  std::int64_t long_press_ns = 2'000'000'000;  // 2 s
};

class ButtonDebouncer {
 public:
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

  explicit ButtonDebouncer(const DebounceSettings& settings = {}, bool initially_pressed = false);

  // Edges must come in time order (older edges than the last are clamped).
  void on_edge(const ButtonEdge& edge);
  // Settles everything that is due at `now_ns`; gestures then wait in pop().
  void advance_to(std::int64_t now_ns);
  bool pop(ButtonGesture& gesture);

  // When advance_to() next has something to decide; kNever when idle.
  std::int64_t next_deadline_ns() const;
  bool stable_pressed() const { return stable_pressed_; }
  std::uint64_t edges_seen() const { return edges_seen_; }
  std::uint64_t gestures_dropped() const { return gestures_dropped_; }

 private:
  void settle_until(std::int64_t now_ns);
  void set_stable(bool pressed, std::int64_t time_ns);
  void emit(ButtonGesture gesture);

  DebounceSettings settings_;
  bool raw_pressed_;
  std::int64_t raw_change_ns_ = 0;
  bool stable_pressed_;
  std::int64_t stable_press_ns_ = 0;
  bool long_reported_ = false;
  std::uint64_t edges_seen_ = 0;
  std::uint64_t gestures_dropped_ = 0;
  std::array<ButtonGesture, 8> queue_{};
  std::size_t queue_head_ = 0, queue_size_ = 0;
};

}  // namespace stridecam
