#include "app/common/spsc_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace stridecam {
namespace {

TEST(SpscQueue, FullIsAnAnswerNotAReallocation) {
  SpscQueue<int, 4> q;
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(99));
  EXPECT_EQ(q.size(), 4u);
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(q.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.pop(v));
  EXPECT_TRUE(q.push(5));  // wraps around
  ASSERT_TRUE(q.pop(v));
  EXPECT_EQ(v, 5);
}

TEST(SpscQueue, TwoThreadsKeepOrderAndLoseNothing) {
  SpscQueue<std::uint64_t, 64> q;
  constexpr std::uint64_t kCount = 200'000;
  std::uint64_t sum = 0, expected_next = 0;
  bool in_order = true;
  std::thread consumer([&] {
    std::uint64_t v = 0;
    while (expected_next < kCount) {
      if (!q.pop(v)) continue;
      in_order = in_order && v == expected_next;
      ++expected_next;
      sum += v;
    }
  });
  for (std::uint64_t i = 0; i < kCount;)
    if (q.push(i)) ++i;
  consumer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(sum, kCount * (kCount - 1) / 2);
}

// The link's packets are written and read in place (claim/commit, front/pop):
// a large element is never copied whole, and the same ordering holds.
TEST(SpscQueue, InPlaceSlotsKeepOrderAcrossThreads) {
  struct Big {
    std::uint64_t index = 0;
    std::uint8_t bytes[256] = {};
  };
  SpscQueue<Big, 8> q;
  EXPECT_EQ(q.front(), nullptr);
  constexpr std::uint64_t kCount = 50'000;
  bool intact = true;
  std::thread consumer([&] {
    for (std::uint64_t expected = 0; expected < kCount;) {
      const Big* b = q.front();
      if (b == nullptr) continue;
      intact =
          intact && b->index == expected && b->bytes[255] == static_cast<std::uint8_t>(expected);
      q.pop();
      ++expected;
    }
  });
  for (std::uint64_t i = 0; i < kCount;) {
    Big* slot = q.claim();
    if (slot == nullptr) continue;
    slot->index = i;
    slot->bytes[255] = static_cast<std::uint8_t>(i);
    q.commit();
    ++i;
  }
  consumer.join();
  EXPECT_TRUE(intact);
  EXPECT_TRUE(q.empty());
  for (int i = 0; i < 8; ++i) {
    ASSERT_NE(q.claim(), nullptr);
    q.commit();
  }
  EXPECT_EQ(q.claim(), nullptr) << "full: no slot, not a reallocation";
}

}  // namespace
}  // namespace stridecam
