// Runs a program of this build as a user would and captures what it says.
// On a cross build the program runs through the same emulator CTest uses.
#pragma once

#include <string>
#include <vector>

namespace stridecam::testing {

struct CommandResult {
  int exit_code = -1;  // -1: did not exit normally (crashed)
  std::string out;
  std::string err;
};

CommandResult run_command(const std::vector<std::string>& argv);

// Starts the program without waiting (its output discarded): the pid to
// signal and wait for, or -1.
int start_command(const std::vector<std::string>& argv);

// The whole file as bytes ("" if it cannot be read).
std::string read_file(const std::string& path);

// A fresh empty directory under the build tree for one test.
std::string fresh_test_dir(const std::string& name);

}  // namespace stridecam::testing
