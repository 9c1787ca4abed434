// stridecam-bench-tracking-cg: the tracking benchmark without OpenCV, for
// callgrind (see callgrind_tracking.sh). Same options as
// `stridecam-bench tracking`; clips must already be rendered.
#include "tests/bench/bench_commands.hpp"

int main(int argc, char** argv) {
  return stridecam::bench::run_tracking_bench(argc, argv);
}
