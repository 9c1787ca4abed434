// Published spatio-temporal parameters of treadmill running, shown beside a
// session's numbers. Only values printed in the cited sources; NaN = not
// reported. The speed is the one the source ran at (or, marked implied,
// stride length x stride frequency).
#pragma once

#include <cmath>

namespace stridecam {

struct PublishedNorm {
  const char* source;
  double speed_mps;
  bool speed_implied;
  double stride_length_m, stride_frequency_hz, contact_time_s, flight_time_s, stride_angle_deg;
};

inline constexpr PublishedNorm kPublishedNorms[] = {
    {"Lucas-Cuevas et al. 2018, Gait &amp; Posture 59:292 (as cited by Ferryanto et al. 2022, "
     "Table 2)",
     2.25 * 1.49, true, 2.25, 1.49, 0.24, 0.12, 3.30},
    {"Fukuchi et al. 2017, PeerJ 5:e3298, subject RBDS001 (force plate)", 3.5, false, 3.5 / 1.43,
     1.43, 0.233, 0.116, NAN},
    {"Ferryanto et al. 2022, ASEAN Eng. J. 12(2), Table 2 (markerless, 1 runner)", 3.58, false,
     3.21, 1.33, 0.26, 0.11, 3.14},
};

}  // namespace stridecam
