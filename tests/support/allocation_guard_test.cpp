#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

namespace stridecam::testing {
namespace {

TEST(AllocationGuard, CountsNothingWhenNothingIsAllocated) {
  int sum = 0;
  AllocationGuard guard;
  for (int i = 0; i < 100; ++i)
    sum += i;
  EXPECT_EQ(guard.allocations(), 0U);
  EXPECT_EQ(sum, 4950);
}

TEST(AllocationGuard, CountsEachOperatorNew) {
  AllocationGuard guard;
  auto a = std::make_unique<int>(1);
  auto b = std::make_unique<int[]>(10);
  EXPECT_EQ(guard.allocations(), 2U);
}

TEST(AllocationGuard, CountsVectorGrowth) {
  std::vector<int> v;
  AllocationGuard guard;
  for (int i = 0; i < 5; ++i)
    v.push_back(i);
  EXPECT_GE(guard.allocations(), 3U);  // 1, 2, 4, 8 capacities
}

TEST(AllocationGuard, CountsMallocWhereItCan) {
  if (!AllocationGuard::counts_malloc()) GTEST_SKIP() << "malloc belongs to the sanitizer here";
  AllocationGuard guard;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_EQ(guard.allocations(), 1U);
}

}  // namespace
}  // namespace stridecam::testing
