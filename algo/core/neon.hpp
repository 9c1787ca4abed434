// NEON intrinsics everywhere: native on ARM, through SIMDe on x86 hosts (which
// maps them onto SSE4.2 with -march=x86-64-v2). Kernels are written once.
#pragma once

#if defined(__aarch64__) || defined(__ARM_NEON)
#include <arm_neon.h>
#define STRIDECAM_NATIVE_NEON 1
#else
#define SIMDE_ENABLE_NATIVE_ALIASES
#include <simde/arm/neon.h>
#define STRIDECAM_NATIVE_NEON 0
#endif
