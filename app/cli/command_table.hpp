// The `stridecam` binary's sub-commands. Each runs with argv[0] = its own name
// and returns the process exit status.
#pragma once

#include <span>
#include <string_view>

#include "app/cli/exit_codes.hpp"

namespace stridecam::cli {

struct Command {
  std::string_view name;
  std::string_view synopsis;  // options, for --help
  std::string_view summary;   // one line
  int (*run)(int argc, char** argv);
};

std::span<const Command> commands();
int run_cli(int argc, char** argv);

// Prints "stridecam <command>: <message>" as the one line on stderr.
void print_error(std::string_view command, std::string_view message);

}  // namespace stridecam::cli
