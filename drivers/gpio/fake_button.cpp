#include "drivers/gpio/fake_button.hpp"

#include <algorithm>
#include <limits>

namespace stridecam {

bool FakeButton::add_edge(bool pressed, std::int64_t time_ns) {
  std::lock_guard lock(mutex_);
  if (size_ == kCapacity) return false;
  edges_[(head_ + size_) % kCapacity] = {pressed, time_ns};
  ++size_;
  return true;
}

bool FakeButton::add_press(std::int64_t time_ns, std::int64_t hold_ns) {
  return add_edge(true, time_ns) && add_edge(false, time_ns + hold_ns);
}

std::size_t FakeButton::pending() const {
  std::lock_guard lock(mutex_);
  return size_;
}

std::int64_t FakeButton::next_time_ns() const {
  std::lock_guard lock(mutex_);
  return size_ == 0 ? std::numeric_limits<std::int64_t>::max() : edges_[head_].time_ns;
}

bool FakeButton::pop_due(std::int64_t now_ns, ButtonEdge& edge) {
  std::lock_guard lock(mutex_);
  if (size_ == 0 || edges_[head_].time_ns > now_ns) return false;
  edge = edges_[head_];
  head_ = (head_ + 1) % kCapacity;
  --size_;
  level_ = edge.pressed;
  return true;
}

Result<bool> FakeButton::wait_edge(std::int64_t timeout_ns, ButtonEdge& edge) {
  if (unplugged_) return Status::error(StatusCode::kUnavailable, "button line went away");
  const std::int64_t deadline_ns = clock_.now_ns() + std::max<std::int64_t>(timeout_ns, 0);
  for (;;) {
    const std::int64_t now_ns = clock_.now_ns();
    if (pop_due(now_ns, edge)) return true;
    if (now_ns >= deadline_ns) return false;
    const std::int64_t next_ns = std::min(next_time_ns(), deadline_ns);
    clock_.sleep_until_ns(std::min(next_ns, now_ns + kRealSliceNs));
  }
}

}  // namespace stridecam
