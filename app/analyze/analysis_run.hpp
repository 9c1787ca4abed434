// The offline pipeline behind `stridecam analyze`: reads every frame of the
// video, runs the per-frame pipeline and writes the contract's files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algo/core/status.hpp"
#include "app/analyze/analyze_options.hpp"

namespace stridecam {

struct AnalysisReport {
  std::int64_t frames = 0;
  std::int64_t valid_frames = 0;
  int strides = 0;
  int steps = 0;  // without a complete stride: the whole steps measured
  // The clip had no empty frames at its start: its background was learned
  // from frames across it.
  bool background_from_clip = false;
  double fps = 0;
  // Sentences the user should see on stderr (also in summary.json's notes).
  std::vector<std::string> warnings;
};

// progress(done, total) is called as frames are read (total < 0 if unknown).
Result<AnalysisReport> run_analysis(const AnalyzeOptions& options,
                                    void (*progress)(void* ctx, std::int64_t done,
                                                     std::int64_t total),
                                    void* progress_ctx);

}  // namespace stridecam
