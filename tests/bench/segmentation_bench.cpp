// stridecam-bench segmentation: our silhouette against the generator's truth
// and against OpenCV MOG2 on the same frames, per scenario, plus the real
// outdoor clip (no truth: the check there is the "runner in view from the
// first frame" report and its --background remedy).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "tests/bench/bench_commands.hpp"
#include "tests/bench/domain_sets.hpp"
#include "tests/bench/segmentation_bench_parts.hpp"

namespace stridecam::bench {
namespace {

constexpr const char* kUsage =
    R"(usage: stridecam-bench segmentation [--scenario NAME] [--seconds S]
                                    [--clip DIR] [--instructions FILE] [--set dev|tune|holdout]

Runs our segmenter and OpenCV MOG2 side by side on each scenario (rendered in
memory by the synthetic generator) and on the real clip, and prints F1/IoU
against truth, ns/frame and, from FILE (written by callgrind_segmentation.sh),
instructions/frame (callgrind runs stridecam-bench-segmentation-cg, which
has no OpenCV videoio: valgrind 3.19 cannot load it).
  --scenario NAME  one of: nominal low-contrast lighting-drift facing-left 60fps
                   1080p-wide long-presence real, or all
  --seconds S      clip length for the synthetic scenarios (default per scenario)
  --clip DIR       a generated clip directory (video.y4m + masks.y4m, or packed) instead
  --set NAME       the randomised domain's dev, tune or holdout set (rendered on first use;
                   default: holdout when neither --scenario nor --clip is given)
)";

const char* const kAllScenarios[] = {"nominal", "low-contrast", "lighting-drift", "facing-left",
                                     "60fps",   "1080p-wide",   "long-presence",  "real"};

// A packed clip (the sets' cache, `stridecam-synth --set`) is unpacked for
// the run, as the tracking benchmark does.
Result<ScenarioRow> run_unpacked_directory(const std::string& dir) {
  const UnpackedClip unpacked(clip_of_directory(dir));
  if (!unpacked.status().is_ok()) return unpacked.status();
  return run_clip_directory(dir);
}

}  // namespace

int run_segmentation_bench(int argc, char** argv) {
  std::string only, clip_dir, set;
  std::filesystem::path instructions_file =
      std::filesystem::path(STRIDECAM_BENCH_CACHE_DIR) / "segmentation_instructions.txt";
  double seconds = 0.0;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--scenario") && has_value) {
      only = argv[++i];
    } else if (!std::strcmp(argv[i], "--seconds") && has_value) {
      seconds = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--clip") && has_value) {
      clip_dir = argv[++i];
    } else if (!std::strcmp(argv[i], "--set") && has_value) {
      set = argv[++i];
    } else if (!std::strcmp(argv[i], "--instructions") && has_value) {
      instructions_file = argv[++i];
    } else {
      std::fputs(kUsage, stderr);
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  if (!clip_dir.empty() && !std::filesystem::is_directory(clip_dir)) {
    std::fprintf(stderr, "stridecam-bench: --clip %s is not a directory\n", clip_dir.c_str());
    return 1;
  }
  // Neither a scenario nor a clip: the domain's holdout set (issue 22).
  if (set.empty() && only.empty() && clip_dir.empty()) set = "holdout";
  cv::setNumThreads(1);  // one core each: the device gives segmentation one core

  std::vector<ScenarioRow> rows;
  const auto run_one = [&](const std::string& name) {
    Result<ScenarioRow> row = name == "real"      ? run_real_clip()
                              : !clip_dir.empty() ? run_unpacked_directory(clip_dir)
                                                  : run_synthetic(name, seconds);
    if (!row) {
      std::fprintf(stderr, "stridecam-bench: %s: %.*s\n", name.c_str(),
                   static_cast<int>(row.status().message().size()), row.status().message().data());
      return false;
    }
    rows.push_back(row.value());
    return true;
  };
  bool ok = true;
  std::vector<SetClip> set_clips;
  if (!set.empty()) {
    auto prepared = prepare_set(set);
    if (!prepared) {
      std::fprintf(stderr, "stridecam-bench: %.*s\n",
                   static_cast<int>(prepared.status().message().size()),
                   prepared.status().message().data());
      return 1;
    }
    set_clips = prepared.value();
    for (const SetClip& c : set_clips) {
      const UnpackedClip unpacked(c);
      Result<ScenarioRow> row =
          unpacked.status().is_ok() ? run_clip_directory(c.dir) : unpacked.status();
      if (!row) {
        // A clip the segmenter refuses scores nothing, and the set goes on.
        std::fprintf(stderr, "stridecam-bench: %s: %.*s\n", c.name.c_str(),
                     static_cast<int>(row.status().message().size()),
                     row.status().message().data());
        ScenarioRow refused;
        refused.name = c.name;
        refused.refused = true;
        refused.note = std::string(row.status().message());
        rows.push_back(refused);
        ok = false;
        continue;
      }
      rows.push_back(row.value());
    }
  } else if (!clip_dir.empty()) {
    ok = run_one(clip_dir);
  } else if (!only.empty() && only != "all") {
    ok = run_one(only);
  } else {
    for (const char* name : kAllScenarios)
      ok = run_one(name) && ok;
  }
  const InstructionCounts instructions = read_instruction_counts(instructions_file);
  if (!set_clips.empty()) {
    std::vector<double> f1;
    for (const ScenarioRow& r : rows)
      f1.push_back(r.ours.f1());
    std::printf("set %s:\n", set.c_str());
    print_axis_breakdown(set_clips, f1, "F1", true);
  }
  print_table(rows, instructions);
  return ok ? 0 : 1;
}

}  // namespace stridecam::bench
