// The real front end for the analysis benchmark: the clip's video through
// the segmenter and the tracker, each frame's pose turned into a
// TrackedFrame (anatomical sides, full-resolution pixels).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "algo/core/status.hpp"
#include "algo/gait/tracked_frame.hpp"

namespace stridecam::bench {

struct TrackedClip {
  std::vector<TrackedFrame> frames;
  Facing facing = Facing::kRight;    // the tracked runner's
  std::optional<double> belt_slope;  // the scene's (FrameTracking::scene_belt_slope)
};

// dir holds video.y4m and scene.json (fps, size) from the generator.
Result<TrackedClip> track_clip(const std::filesystem::path& dir, double fps, int width, int height,
                               std::uint64_t tracker_seed);

}  // namespace stridecam::bench
