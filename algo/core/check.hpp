// Fatal programming errors (a broken invariant, not bad input): print where and
// abort. Bad input is a Status, never a check.
#pragma once

#include <cstdio>
#include <cstdlib>

#define STRIDECAM_CHECK(cond)                                                                \
  do {                                                                                       \
    if (!(cond)) {                                                                           \
      std::fprintf(stderr, "stridecam: internal error: check '%s' failed at %s:%d\n", #cond, \
                   __FILE__, __LINE__);                                                      \
      std::abort();                                                                          \
    }                                                                                        \
  } while (0)
