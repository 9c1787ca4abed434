// File access for the tracking benchmark: the generator's YUV4MPEG2 files
// (luma planes only), its angles.csv truth and the few scene.json numbers
// the benchmark needs. Benchmark-side I/O; nothing here is in algo/.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "drivers/camera/frame_source.hpp"

namespace stridecam::bench::tracking {

// The next frame's Y plane from a clip's .y4m; false at its end (or on a
// corrupt frame, which ends the clip as the benchmarks read it).
bool next_luma(FrameSource& source, ConstGrayView* luma);
// The same with its chroma (empty for a luma-only clip): what the product sees.
bool next_frame(FrameSource& source, ConstYuvView* frame);

// One row of angles.csv: valid flag and the 14 angle columns in file order
// (trunk, pelvis, r_thigh, l_thigh, r_shank, l_shank, r_foot, l_foot, r_hip,
// l_hip, r_knee, l_knee, r_ankle, l_ankle).
struct AngleRow {
  bool valid = false;
  float value[14] = {};
};
Status read_angles_csv(const std::filesystem::path& file, std::vector<AngleRow>* rows);

struct SceneInfo {
  double fps = 0;
  int width = 0;
  int height = 0;
  bool facing_right = true;
  int empty_frames = 0;
  double pixels_per_metre = 0;
  double subject_height_m = 0;
};
Status read_scene_json(const std::filesystem::path& file, SceneInfo* scene);

// Area-average reduction by an integer factor (luma), and the same for masks
// (on when at least half of the block is on).
void reduce_luma(ConstGrayView in, int factor, GrayView out);
void reduce_mask(ConstGrayView in, int factor, GrayView out);

}  // namespace stridecam::bench::tracking
