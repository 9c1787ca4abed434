// The device's allocation-free number formatting.
#include "app/contract/line_builder.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace stridecam::contract {
namespace {

TEST(LineBuilder, WritesFixedPointRoundedHalvesAwayFromZero) {
  std::array<char, 64> buffer{};
  LineBuilder line(buffer);
  line.fixed(1.005, 2).ch(' ').fixed(-2.5, 0).ch(' ').fixed(-0.0004, 3).ch(' ').fixed(7, 0);
  EXPECT_EQ(line.view(), "1.00 -3 0.000 7");
  EXPECT_FALSE(line.overflowed());
}

TEST(LineBuilder, LeavesUnknownAndHugeNumbersEmpty) {
  std::array<char, 64> buffer{};
  LineBuilder line(buffer);
  line.fixed(NAN, 2).ch(',').fixed(INFINITY, 2).ch(',').fixed(1e30, 2).ch(',').u64(1234567890123);
  EXPECT_EQ(line.view(), ",,,1234567890123");
}

TEST(LineBuilder, SaysWhenTheBufferIsFull) {
  std::array<char, 4> buffer{};
  LineBuilder line(buffer);
  line.text("abcdef");
  EXPECT_TRUE(line.overflowed());
  EXPECT_EQ(line.view(), "abcd");
}

}  // namespace
}  // namespace stridecam::contract
