#include "drivers/gpio/button_debouncer.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "drivers/gpio/fake_button.hpp"

namespace stridecam {
namespace {

constexpr std::int64_t kMs = 1'000'000;

std::vector<ButtonGesture> drain(ButtonDebouncer& d) {
  std::vector<ButtonGesture> out;
  for (ButtonGesture g; d.pop(g);)
    out.push_back(g);
  return out;
}

TEST(ButtonDebouncer, CleanPressIsOneShortPressAtRelease) {
  ButtonDebouncer d;
  d.on_edge({true, 100 * kMs});
  d.advance_to(200 * kMs);
  EXPECT_TRUE(d.stable_pressed());
  EXPECT_TRUE(drain(d).empty()) << "a press is reported at its release";
  d.on_edge({false, 300 * kMs});
  d.advance_to(320 * kMs);
  EXPECT_TRUE(drain(d).empty()) << "the release has not held for 30 ms yet";
  d.advance_to(330 * kMs);
  EXPECT_EQ(drain(d), std::vector<ButtonGesture>{ButtonGesture::kShortPress});
}

TEST(ButtonDebouncer, ContactBounceGivesOnePress) {
  ButtonDebouncer d;
  std::int64_t t = 1000 * kMs;
  for (int i = 0; i < 9; ++i)
    d.on_edge({i % 2 == 0, t += 2 * kMs});  // bounces, ends pressed
  d.advance_to(t + 200 * kMs);
  for (int i = 0; i < 9; ++i)
    d.on_edge({i % 2 == 1, t += 300 * kMs + i * kMs});
  d.advance_to(t + 500 * kMs);
  // The second burst alternates 300 ms apart: each level holds, so it is
  // four full presses after the first one.
  EXPECT_EQ(drain(d).size(), 5u);
}

TEST(ButtonDebouncer, GlitchShorterThanDebounceIsIgnored) {
  ButtonDebouncer d;
  d.on_edge({true, 10 * kMs});
  d.on_edge({false, 25 * kMs});  // 15 ms spike
  d.advance_to(1000 * kMs);
  EXPECT_FALSE(d.stable_pressed());
  EXPECT_TRUE(drain(d).empty());
}

TEST(ButtonDebouncer, LongPressReportedWhileHeldAndReleaseIsSilent) {
  ButtonDebouncer d({30 * kMs, 2000 * kMs});
  d.on_edge({true, 0});
  d.advance_to(1999 * kMs);
  EXPECT_TRUE(drain(d).empty());
  EXPECT_EQ(d.next_deadline_ns(), 2000 * kMs);
  d.advance_to(2000 * kMs);
  EXPECT_EQ(drain(d), std::vector<ButtonGesture>{ButtonGesture::kLongPress});
  d.on_edge({false, 5000 * kMs});
  d.advance_to(6000 * kMs);
  EXPECT_TRUE(drain(d).empty());
  EXPECT_EQ(d.next_deadline_ns(), ButtonDebouncer::kNever);
}

TEST(ButtonDebouncer, LateAdvanceStillReportsLongPressBeforeRelease) {
  ButtonDebouncer d({30 * kMs, 2000 * kMs});
  d.on_edge({true, 0});
  d.on_edge({false, 3000 * kMs});  // nobody advanced in between
  d.advance_to(4000 * kMs);
  EXPECT_EQ(drain(d), std::vector<ButtonGesture>{ButtonGesture::kLongPress});
}

TEST(ButtonDebouncer, ButtonHeldAtStartUpIsNotAPress) {
  ButtonDebouncer d({}, /*initially_pressed=*/true);
  d.advance_to(10'000 * kMs);
  d.on_edge({false, 10'100 * kMs});
  d.advance_to(11'000 * kMs);
  EXPECT_TRUE(drain(d).empty());
}

TEST(ButtonDebouncer, StormOfEdgesFasterThanDebounceGivesNothing) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int64_t> gap_ns(0, 29 * kMs);
  ButtonDebouncer d;
  std::int64_t t = 0;
  for (int i = 0; i < 1000; ++i) {
    t += gap_ns(rng);
    d.on_edge({i % 2 == 0, t});
    d.advance_to(t);
  }
  d.on_edge({false, t + kMs});  // ends released
  d.advance_to(t + 10'000 * kMs);
  EXPECT_EQ(d.edges_seen(), 1001u);
  EXPECT_TRUE(drain(d).empty());
  EXPECT_FALSE(d.stable_pressed());
}

TEST(FakeButton, VirtualClockJumpsToTheNextEdgeOrTheTimeout) {
  VirtualClock clock(0);
  FakeButton button(clock);
  ASSERT_TRUE(button.add_press(500 * kMs, 100 * kMs));
  ButtonEdge edge;
  auto got = button.wait_edge(100 * kMs, edge);
  ASSERT_TRUE(got.is_ok());
  EXPECT_FALSE(got.value());
  EXPECT_EQ(clock.now_ns(), 100 * kMs);
  got = button.wait_edge(10'000 * kMs, edge);
  ASSERT_TRUE(got.value());
  EXPECT_TRUE(edge.pressed);
  EXPECT_EQ(edge.time_ns, 500 * kMs);
  EXPECT_EQ(clock.now_ns(), 500 * kMs);
  EXPECT_TRUE(button.read_pressed().value());
  button.unplug();
  EXPECT_EQ(button.wait_edge(kMs, edge).status().code(), StatusCode::kUnavailable);
}

}  // namespace
}  // namespace stridecam
