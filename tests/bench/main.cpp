// stridecam-bench: measurements of the pipeline's stages on generated and
// real clips. Not a test: it prints tables, and its last line is a summary
// a script can parse.
#include <cstdio>
#include <cstring>

#include "tests/bench/bench_commands.hpp"

namespace {

using stridecam::bench::BenchCommand;

constexpr BenchCommand kCommands[] = {
    {"segmentation",
     "silhouette F1/IoU vs truth and vs OpenCV MOG2, time and instructions per frame",
     stridecam::bench::run_segmentation_bench},
    {"tracking", "angles r/RMSE/bias vs truth, swaps, valid frames, cost per frame",
     stridecam::bench::run_tracking_bench},
    {"analysis", "gait events and stride parameters vs force-plate truth",
     stridecam::bench::run_analysis_bench},
};

void print_usage() {
  std::fprintf(stderr,
               "usage: stridecam-bench COMMAND [options]   (COMMAND --help for its options)\n\n");
  for (const BenchCommand& c : kCommands)
    std::fprintf(stderr, "  %-14s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  for (const BenchCommand& c : kCommands) {
    if (std::strcmp(argv[1], c.name) == 0) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "stridecam-bench: unknown command '%s'\n", argv[1]);
  print_usage();
  return 2;
}
