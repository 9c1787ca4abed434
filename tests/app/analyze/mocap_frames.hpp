// Tracked frames made from the real RBDS001 markers (Fukuchi et al. 2017,
// 150 Hz, force-plate events as truth), as if a tracker had found these
// joints in a side view: X forward -> image x, Y up -> image -y, at a known
// scale. The ball of the foot is put on MT1 (heel -> toe = heel -> MT1 /
// kBallOfFootFraction); hip, knee and ankle are the nearest thigh/shank
// cluster markers (good enough for lengths and travel, not for angles).
#pragma once

#include <vector>

#include "algo/gait/tracked_frame.hpp"

namespace stridecam::testing {

struct MocapClip {
  double fps = 0;
  double px_per_m = 0;
  std::vector<TrackedFrame> frames;
};

// first_s..first_s+seconds of the trial; hip_travel_mps moves the whole body
// forward in the image (overground running instead of a treadmill).
MocapClip mocap_clip(double first_s, double seconds, double hip_travel_mps = 0);

}  // namespace stridecam::testing
