// stridecam: the one binary of the device and of offline analysis.
#include "app/cli/command_table.hpp"

int main(int argc, char** argv) {
  return stridecam::cli::run_cli(argc, argv);
}
