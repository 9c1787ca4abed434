// What the fuzz targets share: a failed invariant is a crash the fuzzer (or
// the corpus replay) reports.
#pragma once

#include <cstdlib>

namespace stridecam::fuzz {

inline void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace stridecam::fuzz
