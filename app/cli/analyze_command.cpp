#include <cstdio>

#include "app/analyze/analysis_run.hpp"
#include "app/cli/command_table.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/progress_bar.hpp"

namespace stridecam::cli {

int run_analyze_command(int argc, char** argv) {
  auto options = parse_analyze_options(argc, argv);
  if (!options) {
    print_error("analyze", options.status().message());
    return kExitUsage;
  }
  ProgressBar bar("analyze");
  auto report = run_analysis(
      options.value(),
      [](void* ctx, std::int64_t done, std::int64_t total) {
        static_cast<ProgressBar*>(ctx)->update(done, total);
      },
      &bar);
  bar.finish();
  if (!report) {
    print_error("analyze", report.status().message());
    return kExitFailure;
  }
  for (const std::string& warning : report->warnings)
    print_error("analyze", "warning: " + warning);
  if (report->background_from_clip) {
    std::printf(
        "no empty background at the start of the video: learned it from frames across the "
        "clip (each pixel's median)\n");
  }
  char gait[64];
  if (report->strides == 0 && report->steps > 0)
    std::snprintf(gait, sizeof gait, "no complete stride, %d whole step%s", report->steps,
                  report->steps == 1 ? "" : "s");
  else
    std::snprintf(gait, sizeof gait, "%d stride%s", report->strides,
                  report->strides == 1 ? "" : "s");
  std::printf(
      "analyzed %lld frames at %.2f fps (%lld with a tracked runner, %s); results in %s "
      "(angles.csv, events.csv, summary.json, report.html)\n",
      static_cast<long long>(report->frames), report->fps,
      static_cast<long long>(report->valid_frames), gait, options->out_dir.c_str());
  return kExitOk;
}

}  // namespace stridecam::cli
