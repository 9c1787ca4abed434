#include "app/contract/angles_csv.hpp"

#include <cstdio>

#include "algo/core/check.hpp"
#include "app/contract/line_builder.hpp"

namespace stridecam::contract {

std::array<float, kAngleColumns> angle_columns(const SegmentAngles& s) {
  const JointAngles j = joint_angles_from(s);
  return {s.trunk_deg,         s.pelvis_deg,       s.thigh_deg[kRight], s.thigh_deg[kLeft],
          s.shank_deg[kRight], s.shank_deg[kLeft], s.foot_deg[kRight],  s.foot_deg[kLeft],
          j.hip_deg[kRight],   j.hip_deg[kLeft],   j.knee_deg[kRight],  j.knee_deg[kLeft],
          j.ankle_deg[kRight], j.ankle_deg[kLeft]};
}

std::size_t format_angles_row(char* out, std::size_t capacity, std::int64_t frame, double fps,
                              const SegmentAngles* angles, float fit) {
  std::size_t used = 0;
  const auto print = [&](const char* format, auto... values) {
    const int n = std::snprintf(out + used, capacity - used, format, values...);
    STRIDECAM_CHECK(n > 0 && static_cast<std::size_t>(n) < capacity - used);
    used += static_cast<std::size_t>(n);
  };
  print("%lld,%.6f,%c", static_cast<long long>(frame), static_cast<double>(frame) / fps,
        angles != nullptr ? '1' : '0');
  if (angles == nullptr) {
    for (std::size_t i = 0; i <= kAngleColumns; ++i)  // the angles and fit
      print("%c", ',');
  } else {
    for (float v : angle_columns(*angles))
      print(",%.2f", static_cast<double>(v));
    print(",%.3f", static_cast<double>(fit));
  }
  print("%c", '\n');
  return used;
}

std::string_view format_live_angles_row(std::span<char> buffer, std::uint64_t frame, double time_s,
                                        const SegmentAngles* angles, float fit) {
  LineBuilder line(buffer);
  line.u64(frame).ch(',').fixed(time_s, 6).ch(',').ch(angles != nullptr ? '1' : '0');
  const std::array<float, kAngleColumns> values =
      angles != nullptr ? angle_columns(*angles) : std::array<float, kAngleColumns>{};
  for (float v : values) {
    line.ch(',');
    if (angles != nullptr) line.fixed(v, 2);
  }
  line.ch(',');
  if (angles != nullptr) line.fixed(fit, 3);
  line.ch('\n');
  return line.overflowed() ? std::string_view{} : line.view();
}

}  // namespace stridecam::contract
