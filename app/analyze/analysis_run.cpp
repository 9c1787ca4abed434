#include "app/analyze/analysis_run.hpp"

#include "app/analyze/angles_csv.hpp"
#include "drivers/camera/open_video.hpp"
#include "drivers/storage/atomic_file.hpp"

namespace stridecam {

Result<AnalysisReport> run_analysis(const AnalyzeOptions& options,
                                    void (*progress)(void* ctx, std::int64_t done,
                                                     std::int64_t total),
                                    void* progress_ctx) {
  // Output first: a run that cannot write should fail before minutes of work.
  STRIDECAM_RETURN_IF_ERROR(prepare_output_directory(options.out_dir));
  auto opened = open_video(options.video_path, options.fps_override);
  if (!opened) return opened.status();
  FrameSource& source = *opened.value();

  AtomicFile angles;
  STRIDECAM_RETURN_IF_ERROR(angles.open(options.out_dir, "angles.csv"));
  STRIDECAM_RETURN_IF_ERROR(angles.write(kAnglesCsvHeader));

  AnalysisReport report;
  report.fps = source.info().fps;
  char row[kAnglesRowCapacity];
  Frame frame;
  for (;;) {
    const Status s = source.next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    if (!s) return s;
    // No tracker yet: every frame is reported untracked, never with invented angles.
    const std::size_t n = format_angles_row(row, sizeof row, report.frames, report.fps, nullptr);
    STRIDECAM_RETURN_IF_ERROR(angles.write({row, n}));
    ++report.frames;
    if (progress) progress(progress_ctx, report.frames, source.info().frame_count);
  }
  if (report.frames == 0) {
    return Status::error(StatusCode::kDataLoss, "video '%s' holds no frames",
                         options.video_path.c_str());
  }
  STRIDECAM_RETURN_IF_ERROR(angles.commit());
  return report;
}

}  // namespace stridecam
