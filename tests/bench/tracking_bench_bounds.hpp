// The range of motion on the tracking benchmark: frames the tracker refused
// for a joint outside it (Tracker::out_of_range_frames), and the truth's own
// joint extremes, so the bounds are seen never to exclude real motion.
#pragma once

#include <vector>

#include "algo/body/range_of_motion.hpp"
#include "tests/bench/tracking_bench_io.hpp"

namespace stridecam::bench::tracking {

struct RangeOfMotionTally {
  int refused_frames = 0;        // by the tracker's final guard
  int truth_frames = 0;          // valid truth frames looked at
  int truth_outside_frames = 0;  // truth frames with a joint outside the range
  // Over both sides: hip, knee, ankle (degrees).
  float truth_min_deg[3] = {1e9F, 1e9F, 1e9F};
  float truth_max_deg[3] = {-1e9F, -1e9F, -1e9F};

  void add_truth(const std::vector<AngleRow>& truth, const RangeOfMotion& range);
  void merge(const RangeOfMotionTally& other);
};

// One line: "range_of_motion refused_frames=N truth_outside_frames=M truth hip=[a,b] ...".
void print_range_of_motion(const RangeOfMotionTally& tally);

}  // namespace stridecam::bench::tracking
