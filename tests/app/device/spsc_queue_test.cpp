#include "app/device/spsc_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace stridecam::device {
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

}  // namespace
}  // namespace stridecam::device
