// A ButtonInput that replays timed edges against a MonotonicClock: with a
// VirtualClock, wait_edge() jumps the clock to the next edge (or the timeout),
// so a ten-minute session script runs in microseconds. Edges may be added from
// another thread while the button is in use (tests driving a live controller).
#pragma once

#include <array>
#include <cstddef>
#include <mutex>

#include "drivers/gpio/button_input.hpp"
#include "drivers/gpio/monotonic_clock.hpp"

namespace stridecam {

class FakeButton final : public ButtonInput {
 public:
  static constexpr std::size_t kCapacity = 4096;
  // With a SteadyClock, waits are cut into slices this long so edges added
  // meanwhile are seen promptly.
  static constexpr std::int64_t kRealSliceNs = 5'000'000;

  explicit FakeButton(MonotonicClock& clock) : clock_(clock) {}

  // Edges must come in time order; false when the script is full.
  bool add_edge(bool pressed, std::int64_t time_ns);
  // A clean press: down at `time_ns`, up `hold_ns` later.
  bool add_press(std::int64_t time_ns, std::int64_t hold_ns);
  std::size_t pending() const;
  void unplug() { unplugged_ = true; }

  Result<bool> wait_edge(std::int64_t timeout_ns, ButtonEdge& edge) override;
  Result<bool> read_pressed() override { return level_; }

 private:
  bool pop_due(std::int64_t now_ns, ButtonEdge& edge);
  std::int64_t next_time_ns() const;

  MonotonicClock& clock_;
  mutable std::mutex mutex_;
  std::array<ButtonEdge, kCapacity> edges_{};
  std::size_t head_ = 0, size_ = 0;
  bool level_ = false;
  bool unplugged_ = false;
};

}  // namespace stridecam
