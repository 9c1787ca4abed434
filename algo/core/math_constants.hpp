// Unit conversions and the missing-value marker, spelled once. The float
// conversions are the literals the tracker has always used (float, not
// M_PI / 180 in double), so results stay bit-identical.
#pragma once

#include <limits>

namespace stridecam {

inline constexpr float kRadPerDeg = 0.017453292519943295F;
inline constexpr float kDegPerRad = 57.29577951308232F;

// A number that is not there (an untracked frame, an unknown length).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace stridecam
