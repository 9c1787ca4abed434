#include "drivers/gpio/fake_led.hpp"

#include "algo/core/check.hpp"

namespace stridecam {

Status FakeLed::set(bool on) {
  if (fail_) return Status::error(StatusCode::kIoError, "LED line write failed");
  if (on == on_ && total_changes_ > 0) return Status::ok();
  on_ = on;
  ring_[total_changes_ % kCapacity] = {on, clock_.now_ns()};
  ++total_changes_;
  return Status::ok();
}

const LedChange& FakeLed::recent(std::size_t i) const {
  STRIDECAM_CHECK(i < total_changes_ && i < kCapacity);
  return ring_[(total_changes_ - 1 - i) % kCapacity];
}

}  // namespace stridecam
