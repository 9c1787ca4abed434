// The analysis step after the frame loop of `stridecam analyze`: smooths and
// analyses the tracked frames and writes angles.csv, events.csv, summary.json
// and report.html into a directory: the staged folder that replaces --out
// whole (app/analyze/analysis_run.cpp), so a failure (no runner, no complete
// stride, a full disk) leaves the previous set as it was.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "algo/core/status.hpp"
#include "algo/gait/tracked_frame.hpp"
#include "app/analyze/analyze_options.hpp"
#include "app/analyze/overlay_video.hpp"

namespace stridecam {

// The files write_gait_outputs() writes.
inline constexpr std::string_view kGaitOutputFiles[] = {"angles.csv", "events.csv", "summary.json",
                                                        "report.html"};

struct GaitOutputsReport {
  std::int64_t valid_frames = 0;
  int strides = 0;
  int steps = 0;  // without a complete stride: the whole steps measured
  int events = 0;
};

// The scene as the command line describes it; the caller adds what the video
// and calibration tell (fps, size, px_per_m).
AnalysisScene scene_from_options(const AnalyzeOptions& options, double fps, int width_px,
                                 int height_px);

// overlay.out_path empty: no overlay video. The overlay draws the frames
// as given (the tracker's joints). `extra_notes` join the analysis's notes
// (summary.json, report.html).
Result<GaitOutputsReport> write_gait_outputs(std::span<const TrackedFrame> frames,
                                             const AnalysisScene& scene, const std::string& out_dir,
                                             const OverlayRequest& overlay = {},
                                             std::span<const std::string> extra_notes = {});

}  // namespace stridecam
