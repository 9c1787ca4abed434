#include "app/analyze/gait_outputs.hpp"

#include <filesystem>

#include "algo/gait/gait_analysis.hpp"
#include "app/analyze/report_html.hpp"
#include "app/contract/angles_csv.hpp"
#include "app/contract/events_csv.hpp"
#include "app/contract/summary_json.hpp"
#include "drivers/storage/atomic_file.hpp"

namespace stridecam {

AnalysisScene scene_from_options(const AnalyzeOptions& options, double fps, int width_px,
                                 int height_px) {
  AnalysisScene scene;
  scene.fps = fps;
  scene.width_px = width_px;
  scene.height_px = height_px;
  scene.video_name = std::filesystem::path(options.video_path).filename().string();
  scene.subject_height_m = options.subject_height_m;
  scene.belt_speed_mps = options.belt_speed_mps;
  return scene;
}

Result<GaitOutputsReport> write_gait_outputs(std::span<const TrackedFrame> frames,
                                             const AnalysisScene& scene, const std::string& out_dir,
                                             const OverlayRequest& overlay,
                                             std::span<const std::string> extra_notes) {
  auto analyzed = analyze_gait(frames, scene);
  if (!analyzed) {
    if (!(scene.fps > 0))
      return Status::error(StatusCode::kInvalidArgument, "the video has no frame rate: give --fps");
    return analyzed.status();
  }
  GaitAnalysis& a = analyzed.value();
  // The analysis names what is missing; analyze names the flags that give it.
  for (std::string& note : a.notes)
    if (note == kNoteNoBeltSpeedNorScale)
      note =
          "no belt speed: give --belt-speed, or --calibration or --subject-height to estimate it";
  a.notes.insert(a.notes.end(), extra_notes.begin(), extra_notes.end());

  AtomicFile angles, events, summary, report;
  STRIDECAM_RETURN_IF_ERROR(angles.open(out_dir, kGaitOutputFiles[0]));
  STRIDECAM_RETURN_IF_ERROR(events.open(out_dir, kGaitOutputFiles[1]));
  STRIDECAM_RETURN_IF_ERROR(summary.open(out_dir, kGaitOutputFiles[2]));
  STRIDECAM_RETURN_IF_ERROR(report.open(out_dir, kGaitOutputFiles[3]));

  STRIDECAM_RETURN_IF_ERROR(angles.write(contract::kAnglesCsvHeader));
  char row[contract::kAnglesRowCapacity];
  for (std::size_t i = 0; i < a.angles.size(); ++i) {
    // The contract's valid = tracked: a gap the spline bridges stays empty here
    // (its filled values feed the gait-cycle curves only).
    const bool tracked = frames[i].valid && a.angles_valid[i];
    const std::size_t n =
        contract::format_angles_row(row, sizeof row, static_cast<std::int64_t>(i), a.fps,
                                    tracked ? &a.angles[i] : nullptr, frames[i].fit);
    STRIDECAM_RETURN_IF_ERROR(angles.write({row, n}));
  }
  STRIDECAM_RETURN_IF_ERROR(events.write(contract::format_events_csv(a.events)));
  STRIDECAM_RETURN_IF_ERROR(summary.write(contract::format_summary_json(a)));
  STRIDECAM_RETURN_IF_ERROR(report.write(format_report_html(a, scene, frames)));
  if (!overlay.out_path.empty()) STRIDECAM_RETURN_IF_ERROR(write_overlay_video(overlay, frames, a));
  STRIDECAM_RETURN_IF_ERROR(angles.commit());
  STRIDECAM_RETURN_IF_ERROR(events.commit());
  STRIDECAM_RETURN_IF_ERROR(report.commit());
  STRIDECAM_RETURN_IF_ERROR(summary.commit());

  GaitOutputsReport r;
  r.valid_frames = a.valid_frames;
  r.strides = a.all.strides;
  r.steps = a.all.steps;
  r.events = static_cast<int>(a.events.size());
  return r;
}

}  // namespace stridecam
