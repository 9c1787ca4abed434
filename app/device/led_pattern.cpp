#include "app/device/led_pattern.hpp"

#include <array>
#include <limits>
#include <span>

namespace stridecam {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Durations of alternating levels, starting with "on"; the cycle repeats.
struct Cycle {
  std::array<std::int64_t, 8> steps_ns{};
  int count = 0;  // 0: constant level `constant_on`
  bool constant_on = false;
};

constexpr Cycle cycle_of(LedPattern pattern) {
  switch (pattern) {
    case LedPattern::kOff:
      return {{}, 0, false};
    case LedPattern::kIdle:
      return {{100 * kMs, 1900 * kMs}, 2};
    case LedPattern::kLearning:
      return {{250 * kMs, 250 * kMs}, 2};
    case LedPattern::kGenerating:
      return {{100 * kMs, 100 * kMs}, 2};
    case LedPattern::kTracking:
      return {{}, 0, true};
    case LedPattern::kStopping:
      return {{400 * kMs, 100 * kMs}, 2};
    case LedPattern::kError:
      return {{100 * kMs, 150 * kMs, 100 * kMs, 150 * kMs, 100 * kMs, 1400 * kMs}, 6};
  }
  return {};
}

std::int64_t period_ns(const Cycle& c) {
  std::int64_t sum = 0;
  for (int i = 0; i < c.count; ++i)
    sum += c.steps_ns[i];
  return sum;
}

}  // namespace

const char* led_pattern_name(LedPattern pattern) {
  switch (pattern) {
    case LedPattern::kOff:
      return "off";
    case LedPattern::kIdle:
      return "idle";
    case LedPattern::kLearning:
      return "learning";
    case LedPattern::kGenerating:
      return "generating";
    case LedPattern::kTracking:
      return "tracking";
    case LedPattern::kStopping:
      return "stopping";
    case LedPattern::kError:
      return "error";
  }
  return "?";
}

bool led_level_at(LedPattern pattern, std::int64_t elapsed_ns) {
  const Cycle c = cycle_of(pattern);
  if (c.count == 0) return c.constant_on;
  std::int64_t t = (elapsed_ns < 0 ? 0 : elapsed_ns) % period_ns(c);
  for (int i = 0; i < c.count; ++i) {
    if (t < c.steps_ns[i]) return i % 2 == 0;
    t -= c.steps_ns[i];
  }
  return false;
}

std::int64_t led_next_change_ns(LedPattern pattern, std::int64_t elapsed_ns) {
  const Cycle c = cycle_of(pattern);
  if (c.count == 0) return std::numeric_limits<std::int64_t>::max();
  if (elapsed_ns < 0) elapsed_ns = 0;
  const std::int64_t period = period_ns(c);
  const std::int64_t cycle_start = elapsed_ns / period * period;
  std::int64_t edge = cycle_start;
  for (int i = 0; i < c.count; ++i) {
    edge += c.steps_ns[i];
    if (edge > elapsed_ns) return edge;
  }
  return cycle_start + period + c.steps_ns[0];
}

void LedPatternPlayer::set_pattern(LedPattern pattern, std::int64_t now_ns) {
  if (pattern == pattern_ && has_level_) return;
  pattern_ = pattern;
  started_ns_ = now_ns;
  has_level_ = false;
  update(now_ns);
}

void LedPatternPlayer::update(std::int64_t now_ns) {
  const bool level = led_level_at(pattern_, now_ns - started_ns_);
  if (has_level_ && level == level_) return;
  if (!led_.set(level)) {
    ++write_failures_;
    return;  // tried again at the next update
  }
  level_ = level;
  has_level_ = true;
}

std::int64_t LedPatternPlayer::next_change_ns(std::int64_t now_ns) const {
  const std::int64_t next = led_next_change_ns(pattern_, now_ns - started_ns_);
  return next == std::numeric_limits<std::int64_t>::max() ? next : started_ns_ + next;
}

}  // namespace stridecam
