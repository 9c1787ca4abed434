// The benchmark's table and its one-line summary.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "tests/bench/segmentation_bench_parts.hpp"

namespace stridecam::bench {

InstructionCounts read_instruction_counts(const std::filesystem::path& file) {
  InstructionCounts c;
  std::FILE* f = std::fopen(file.c_str(), "r");
  if (!f) return c;
  c.valid = std::fscanf(f, "ours_instr_per_frame=%lf mog2_instr_per_frame=%lf size=%dx%d frames=%d",
                        &c.ours_per_frame, &c.mog2_per_frame, &c.width, &c.height, &c.frames) == 5;
  std::fclose(f);
  return c;
}

void print_table(const std::vector<ScenarioRow>& rows, const InstructionCounts& instr) {
  std::printf("%-15s %-8s %6s | %7s %7s %6s %6s %7s | %7s %7s | %8s | %10s %10s | %10s %10s\n",
              "scenario", "size", "frames", "ours_f1", "ours_iou", "prec", "recall", "shadow%",
              "mog2_f1", "mog2_iou", "f1_gain", "ours_ns", "mog2_ns", "ours_instr", "mog2_instr");
  std::vector<double> f1s;
  std::uint64_t shadow = 0, shadow_as_runner = 0;
  double f1_min = std::numeric_limits<double>::infinity(), mog2_f1_min = f1_min;
  double min_gain = f1_min;
  std::uint64_t allocations = 0;
  int tracked = 0;
  for (const ScenarioRow& r : rows) {
    char size[24];
    std::snprintf(size, sizeof size, "%dx%d", r.width, r.height);
    const double n = std::max(1, r.tracked);
    char ours_instr[24] = "-", mog2_instr[24] = "-";
    if (instr.valid && r.name == "nominal") {
      std::snprintf(ours_instr, sizeof ours_instr, "%.3gM", instr.ours_per_frame / 1e6);
      std::snprintf(mog2_instr, sizeof mog2_instr, "%.3gM", instr.mog2_per_frame / 1e6);
    }
    if (r.has_truth) {
      std::printf(
          "%-15s %-8s %6d | %7.4f %7.4f %6.3f %6.3f %7.2f | %7.4f %7.4f | %+8.4f | %10.0f %10.0f | "
          "%10s %10s\n",
          r.name.c_str(), size, r.frames, r.ours.f1(), r.ours.iou(), r.ours.precision(),
          r.ours.recall(), r.ours.shadow_pct(), r.mog2.f1(), r.mog2.iou(),
          r.ours.f1() - r.mog2.f1(), r.ours_ns / n, r.mog2_ns / n, ours_instr, mog2_instr);
      f1_min = std::min(f1_min, r.ours.f1());
      f1s.push_back(r.ours.f1());
      shadow += r.ours.shadow;
      shadow_as_runner += r.ours.shadow_as_runner;
      if (r.refused) {
        std::printf("%-15s   refused: %s\n", "", r.note.c_str());
      } else {
        mog2_f1_min = std::min(mog2_f1_min, r.mog2.f1());
        min_gain = std::min(min_gain, r.ours.f1() - r.mog2.f1());
      }
    } else {
      std::printf(
          "%-15s %-8s %6d | %7s %7s %6s %6s %7s | %7s %7s | %8s | %10.0f %10.0f | %10s %10s\n",
          r.name.c_str(), size, r.frames, "n/a", "", "", "", "", "n/a", "", "", r.ours_ns / n,
          r.mog2_ns / n, ours_instr, mog2_instr);
      std::printf("%-15s   no truth: %s; foreground fraction ours %.3f, mog2 %.3f\n", "",
                  r.note.c_str(), r.ours_foreground / n, r.mog2_foreground / n);
    }
    if (r.measures_absorption) {
      std::printf(
          "%-15s   absorption: ours F1 first minute %.4f, last minute %.4f (delta %+.4f); "
          "mog2 %.4f -> %.4f\n",
          "", r.first_minute.f1(), r.last_minute.f1(), r.last_minute.f1() - r.first_minute.f1(),
          r.mog2_first_minute.f1(), r.mog2_last_minute.f1());
    }
    allocations += r.allocations;
    tracked += r.tracked;
  }
  if (instr.valid) {
    std::printf(
        "instructions/frame (callgrind, host build, %dx%d, %d steady-state frames): "
        "ours %.0f, mog2 %.0f\n",
        instr.width, instr.height, instr.frames, instr.ours_per_frame, instr.mog2_per_frame);
  } else {
    std::printf("instructions/frame: not measured (run tests/bench/callgrind_segmentation.sh)\n");
  }
  std::printf("min F1 gain over MOG2: %+.4f\n", min_gain);
  if (!f1s.empty()) {
    std::sort(f1s.begin(), f1s.end());
    const std::size_t n = f1s.size();
    const double median = n % 2 ? f1s[n / 2] : 0.5 * (f1s[n / 2 - 1] + f1s[n / 2]);
    std::printf(
        "F1 median %.4f over %zu clips; truth shadow pixels taken as runner %.2f %%\n", median, n,
        shadow ? 100.0 * static_cast<double>(shadow_as_runner) / static_cast<double>(shadow) : 0.0);
  }
  const double ratio = instr.valid && instr.ours_per_frame > 0
                           ? instr.mog2_per_frame / instr.ours_per_frame
                           : std::numeric_limits<double>::quiet_NaN();
  const double per_frame = tracked ? static_cast<double>(allocations) / tracked : 0.0;
  std::printf(
      "segmentation f1_min=%.4f mog2_f1_min=%.4f instr_ratio_vs_mog2=%.2f allocs_per_frame=%.0f\n",
      std::isfinite(f1_min) ? f1_min : 0.0, std::isfinite(mog2_f1_min) ? mog2_f1_min : 0.0, ratio,
      std::ceil(per_frame));
}

}  // namespace stridecam::bench
