// Counts heap allocations (operator new and, outside sanitizer builds, malloc,
// calloc and realloc) made by any thread while a guard is alive, so a test can
// assert that a steady-state frame loop allocates nothing:
//
//   AllocationGuard guard;
//   for (int i = 0; i < 600; ++i) pipeline.process(frame);
//   EXPECT_EQ(guard.allocations(), 0U);
//
// Link the `stridecam_allocation_guard` library into the test binary.
#pragma once

#include <cstdint>

namespace stridecam::testing {

class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;

  std::uint64_t allocations() const;  // since construction
  // True where malloc-family calls are counted too (not under ASan, which owns malloc).
  static bool counts_malloc();

 private:
  std::uint64_t start_;
};

}  // namespace stridecam::testing
