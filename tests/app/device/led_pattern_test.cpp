#include "app/device/led_pattern.hpp"

#include <gtest/gtest.h>

#include "drivers/gpio/fake_led.hpp"
#include "drivers/gpio/monotonic_clock.hpp"

namespace stridecam {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Plays `pattern` for `duration_ns` as the controller does (updating at each
// next change) and returns how many times the LED switched on.
int flashes(LedPattern pattern, std::int64_t duration_ns) {
  VirtualClock clock(1000 * kMs);
  FakeLed led(clock);
  LedPatternPlayer player(led);
  const std::int64_t start = clock.now_ns();
  player.set_pattern(pattern, start);
  while (clock.now_ns() < start + duration_ns) {
    const std::int64_t next = player.next_change_ns(clock.now_ns());
    if (next >= start + duration_ns) break;  // [start, start + duration)
    clock.sleep_until_ns(next);
    player.update(clock.now_ns());
  }
  int ons = 0;
  for (std::size_t i = 0; i < led.changes(); ++i)
    ons += led.recent(i).on;
  return ons;
}

TEST(LedPattern, EachStateHasItsRhythm) {
  EXPECT_EQ(flashes(LedPattern::kIdle, 10'000 * kMs), 5);         // one per 2 s
  EXPECT_EQ(flashes(LedPattern::kLearning, 10'000 * kMs), 20);    // 2 Hz
  EXPECT_EQ(flashes(LedPattern::kGenerating, 10'000 * kMs), 50);  // 5 Hz
  EXPECT_EQ(flashes(LedPattern::kError, 4'000 * kMs), 6);         // 3 per 2 s
  EXPECT_EQ(flashes(LedPattern::kTracking, 10'000 * kMs), 1);     // steady on
  EXPECT_EQ(flashes(LedPattern::kOff, 10'000 * kMs), 0);
}

TEST(LedPattern, LevelFollowsTheCycle) {
  EXPECT_TRUE(led_level_at(LedPattern::kIdle, 0));
  EXPECT_TRUE(led_level_at(LedPattern::kIdle, 99 * kMs));
  EXPECT_FALSE(led_level_at(LedPattern::kIdle, 100 * kMs));
  EXPECT_TRUE(led_level_at(LedPattern::kIdle, 2050 * kMs));
  EXPECT_EQ(led_next_change_ns(LedPattern::kIdle, 100 * kMs), 2000 * kMs);
  EXPECT_FALSE(led_level_at(LedPattern::kError, 120 * kMs));
  EXPECT_TRUE(led_level_at(LedPattern::kError, 260 * kMs));
}

TEST(LedPatternPlayer, SamePatternDoesNotRestartAndFailedWritesAreCounted) {
  VirtualClock clock(0);
  FakeLed led(clock);
  LedPatternPlayer player(led);
  player.set_pattern(LedPattern::kIdle, 0);
  EXPECT_TRUE(led.is_on());
  clock.sleep_until_ns(150 * kMs);
  player.update(clock.now_ns());
  EXPECT_FALSE(led.is_on());
  player.set_pattern(LedPattern::kIdle, clock.now_ns());  // no restart: stays off
  EXPECT_FALSE(led.is_on());
  led.fail_writes(true);
  player.set_pattern(LedPattern::kTracking, clock.now_ns());
  EXPECT_EQ(player.write_failures(), 1u);
  led.fail_writes(false);
  player.update(clock.now_ns());
  EXPECT_TRUE(led.is_on());
}

}  // namespace
}  // namespace stridecam
