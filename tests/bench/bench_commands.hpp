// The stridecam-bench sub-commands. Each stage adds its entry point here and
// one line to the table in main.cpp.
#pragma once

namespace stridecam::bench {

struct BenchCommand {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);  // argv[0] is the sub-command's name
};

int run_segmentation_bench(int argc, char** argv);
int run_tracking_bench(int argc, char** argv);
int run_analysis_bench(int argc, char** argv);

}  // namespace stridecam::bench
