// Angles in degrees wrapped to (-180, 180], the contract's range of a segment
// angle (shared/docs/contract.md section 1): exactly -180 reads +180, and any
// number of whole turns is removed.
#pragma once

#include <cmath>

namespace stridecam {

inline double wrap_deg(double deg) {
  double r = std::fmod(deg, 360.0);  // exact, in (-360, 360)
  if (r <= -180.0) r += 360.0;
  if (r > 180.0) r -= 360.0;
  return r;
}

inline float wrap_deg(float deg) {
  return static_cast<float>(wrap_deg(static_cast<double>(deg)));
}

}  // namespace stridecam
