// The pieces of the segmentation benchmark: one scenario's run and the table.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "algo/core/status.hpp"
#include "tests/bench/mask_scores.hpp"

namespace stridecam::bench {

struct ScenarioRow {
  std::string name;
  int width = 0, height = 0;                            // processing size
  int frames = 0;                                       // all frames of the clip
  int tracked = 0;                                      // frames after learning
  MaskScores ours, mog2;                                // pooled over tracked frames with truth
  double ours_ns = 0.0, mog2_ns = 0.0;                  // sums over tracked frames
  std::uint64_t allocations = 0;                        // ours, over tracked frames
  double ours_foreground = 0.0, mog2_foreground = 0.0;  // mean fractions (clips without truth)
  bool has_truth = true;
  bool measures_absorption = false;
  bool refused = false;  // the segmenter refused the clip (scores nothing; note says why)
  MaskScores first_minute, last_minute;  // long presence: after the runner appears, and at the end
  MaskScores mog2_first_minute, mog2_last_minute;
  std::string note;
};

Result<ScenarioRow> run_synthetic(const std::string& scenario, double seconds_override);
Result<ScenarioRow> run_clip_directory(const std::filesystem::path& dir);
Result<ScenarioRow> run_real_clip();

struct InstructionCounts {
  bool valid = false;
  double ours_per_frame = 0.0, mog2_per_frame = 0.0;
  int width = 0, height = 0, frames = 0;
};
InstructionCounts read_instruction_counts(const std::filesystem::path& file);

void print_table(const std::vector<ScenarioRow>& rows, const InstructionCounts& instructions);

}  // namespace stridecam::bench
