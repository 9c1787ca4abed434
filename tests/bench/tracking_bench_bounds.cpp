#include "tests/bench/tracking_bench_bounds.hpp"

#include <cstdio>

namespace stridecam::bench::tracking {

void RangeOfMotionTally::add_truth(const std::vector<AngleRow>& truth, const RangeOfMotion& range) {
  for (const AngleRow& row : truth) {
    if (!row.valid) continue;
    JointAngles j;
    for (int side = 0; side < 2; ++side) {  // angles.csv: r_hip, l_hip, r_knee, ... from column 8
      j.hip_deg[side] = row.value[8 + side];
      j.knee_deg[side] = row.value[10 + side];
      j.ankle_deg[side] = row.value[12 + side];
    }
    ++truth_frames;
    if (!within_range_of_motion(j, range)) ++truth_outside_frames;
    const float* joints[3] = {j.hip_deg, j.knee_deg, j.ankle_deg};
    for (int k = 0; k < 3; ++k) {
      for (int side = 0; side < 2; ++side) {
        const float v = joints[k][side];
        truth_min_deg[k] = v < truth_min_deg[k] ? v : truth_min_deg[k];
        truth_max_deg[k] = v > truth_max_deg[k] ? v : truth_max_deg[k];
      }
    }
  }
}

void RangeOfMotionTally::merge(const RangeOfMotionTally& o) {
  refused_frames += o.refused_frames;
  truth_frames += o.truth_frames;
  truth_outside_frames += o.truth_outside_frames;
  for (int k = 0; k < 3; ++k) {
    truth_min_deg[k] =
        o.truth_min_deg[k] < truth_min_deg[k] ? o.truth_min_deg[k] : truth_min_deg[k];
    truth_max_deg[k] =
        o.truth_max_deg[k] > truth_max_deg[k] ? o.truth_max_deg[k] : truth_max_deg[k];
  }
}

void print_range_of_motion(const RangeOfMotionTally& t) {
  const RangeOfMotion r;
  std::printf(
      "range_of_motion refused_frames=%d truth_outside_frames=%d/%d truth hip=[%.1f,%.1f] "
      "knee=[%.1f,%.1f] ankle=[%.1f,%.1f] bounds hip=[%.0f,%.0f] knee=[%.0f,%.0f] "
      "ankle=[%.0f,%.0f]\n",
      t.refused_frames, t.truth_outside_frames, t.truth_frames, t.truth_min_deg[0],
      t.truth_max_deg[0], t.truth_min_deg[1], t.truth_max_deg[1], t.truth_min_deg[2],
      t.truth_max_deg[2], r.hip_min_deg, r.hip_max_deg, r.knee_min_deg, r.knee_max_deg,
      r.ankle_min_deg, r.ankle_max_deg);
}

}  // namespace stridecam::bench::tracking
