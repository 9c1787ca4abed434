// A LedOutput that records every change with its time on a MonotonicClock, in
// a fixed-capacity ring (the oldest changes are overwritten).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/gpio/led_output.hpp"
#include "drivers/gpio/monotonic_clock.hpp"

namespace stridecam {

struct LedChange {
  bool on = false;
  std::int64_t time_ns = 0;
};

class FakeLed final : public LedOutput {
 public:
  static constexpr std::size_t kCapacity = 1024;

  explicit FakeLed(const MonotonicClock& clock) : clock_(clock) {}
  Status set(bool on) override;

  bool is_on() const { return on_; }
  std::size_t changes() const { return total_changes_; }
  // The i-th most recent change (0 = latest); i < min(changes(), kCapacity).
  const LedChange& recent(std::size_t i) const;
  void fail_writes(bool fail) { fail_ = fail; }

 private:
  const MonotonicClock& clock_;
  std::array<LedChange, kCapacity> ring_{};
  std::size_t total_changes_ = 0;
  bool on_ = false;
  bool fail_ = false;
};

}  // namespace stridecam
