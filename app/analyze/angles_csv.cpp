#include "app/analyze/angles_csv.hpp"

#include <cstdio>

#include "algo/core/check.hpp"

namespace stridecam {

std::size_t format_angles_row(char* out, std::size_t capacity, std::int64_t frame, double fps,
                              const SegmentAngles* angles) {
  const double time_s = static_cast<double>(frame) / fps;
  int n = 0;
  if (angles == nullptr) {
    n = std::snprintf(out, capacity, "%lld,%.6f,0,,,,,,,,,,,,,,\n", static_cast<long long>(frame),
                      time_s);
  } else {
    const SegmentAngles& s = *angles;
    const JointAngles j = joint_angles_from(s);
    n = std::snprintf(
        out, capacity,
        "%lld,%.6f,1,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n",
        static_cast<long long>(frame), time_s, s.trunk_deg, s.pelvis_deg, s.thigh_deg[kRight],
        s.thigh_deg[kLeft], s.shank_deg[kRight], s.shank_deg[kLeft], s.foot_deg[kRight],
        s.foot_deg[kLeft], j.hip_deg[kRight], j.hip_deg[kLeft], j.knee_deg[kRight],
        j.knee_deg[kLeft], j.ankle_deg[kRight], j.ankle_deg[kLeft]);
  }
  STRIDECAM_CHECK(n > 0 && static_cast<std::size_t>(n) < capacity);
  return static_cast<std::size_t>(n);
}

}  // namespace stridecam
