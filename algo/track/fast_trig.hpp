// sin/cos from a fixed polynomial, so the arm64 build and the x86 build get
// bit-identical rotations (libm's sinf differs between glibc's per-arch and
// FMA-dispatched variants). With -ffp-contract=off on this library every
// operation below is one IEEE-rounded float step on both instruction sets.
// Accurate to ~2e-7 for |angle| < 100 rad; poses never leave +-2 pi.
#pragma once

#include <cmath>

namespace stridecam {

inline void sin_cos(float angle_rad, float* sin_out, float* cos_out) {
  const float quadrant = std::nearbyint(angle_rad * 0.636619772F);  // 2 / pi
  // Cody-Waite split of pi/2 keeps the reduction exact enough in float.
  const float r = (angle_rad - quadrant * 1.5703125F) - quadrant * 4.83826794897e-4F;
  const float r2 = r * r;
  const float s =
      r * (1.0F + r2 * (-1.66666667e-1F +
                        r2 * (8.33333333e-3F + r2 * (-1.98412698e-4F + r2 * 2.75573192e-6F))));
  const float c =
      1.0F + r2 * (-0.5F + r2 * (4.16666667e-2F + r2 * (-1.38888889e-3F + r2 * 2.48015873e-5F)));
  switch (static_cast<int>(quadrant) & 3) {
    case 0:
      *sin_out = s;
      *cos_out = c;
      break;
    case 1:
      *sin_out = c;
      *cos_out = -s;
      break;
    case 2:
      *sin_out = -s;
      *cos_out = -c;
      break;
    default:
      *sin_out = -c;
      *cos_out = s;
      break;
  }
}

}  // namespace stridecam
