// Time for the device's control loop, behind an interface so tests run it on
// a virtual clock (pigweed's mock habit): SteadyClock is CLOCK_MONOTONIC and
// really sleeps; VirtualClock jumps to the requested time at once.
#pragma once

#include <atomic>
#include <cstdint>
#include <ctime>

namespace stridecam {

class MonotonicClock {
 public:
  virtual ~MonotonicClock() = default;
  virtual std::int64_t now_ns() const = 0;
  // Returns at `deadline_ns` or a little later (never earlier).
  virtual void sleep_until_ns(std::int64_t deadline_ns) = 0;
};

class SteadyClock final : public MonotonicClock {
 public:
  std::int64_t now_ns() const override {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  }
  void sleep_until_ns(std::int64_t deadline_ns) override {
    const timespec ts{static_cast<time_t>(deadline_ns / 1'000'000'000),
                      static_cast<long>(deadline_ns % 1'000'000'000)};
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
  }
};

class VirtualClock final : public MonotonicClock {
 public:
  explicit VirtualClock(std::int64_t start_ns = 0) : now_ns_(start_ns) {}
  std::int64_t now_ns() const override { return now_ns_.load(std::memory_order_acquire); }
  void sleep_until_ns(std::int64_t deadline_ns) override {
    if (deadline_ns > now_ns()) now_ns_.store(deadline_ns, std::memory_order_release);
  }
  void advance_ns(std::int64_t delta_ns) { sleep_until_ns(now_ns() + delta_ns); }

 private:
  std::atomic<std::int64_t> now_ns_;
};

}  // namespace stridecam
