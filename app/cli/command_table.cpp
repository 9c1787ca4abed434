#include "app/cli/command_table.hpp"

#include <cstdio>
#include <string>

#include "app/cli/calibrate_command.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/protocol_commands.hpp"
#include "app/device/device_command.hpp"

namespace stridecam::cli {
namespace {

constexpr Command kCommands[] = {
    {"analyze",
     "VIDEO --out DIR [--fps F] [--subject-height M] [--belt-speed MPS] [--calibration FILE]\n"
     "                  [--facing auto|left|right] [--background IMAGE] [--overlay FILE]",
     "analyse a recorded video offline: angles.csv (and more) in DIR", run_analyze_command},
    {"calibrate", kCalibrateSynopsis, kCalibrateSummary, run_calibrate_command},
    {"devices", "", "list the cameras and GPIO chips this board offers", run_devices_command},
    {"run", "[--config FILE]",
     "the board service: wait for the button, track, record and stream sessions",
     device::run_device_command},
    {"replay", kReplaySynopsis, kReplaySummary, run_replay_command},
    {"decode", kDecodeSynopsis, kDecodeSummary, run_decode_command},
};

void print_help(std::FILE* out) {
  std::fprintf(out,
               "stridecam %s - markerless running analysis from a side-view treadmill camera\n\n"
               "usage: stridecam <command> [options]\n"
               "       stridecam --version | --help\n\ncommands:\n",
               STRIDECAM_VERSION);
  for (const Command& c : kCommands)
    std::fprintf(out, "  %-10s %.*s\n", std::string(c.name).c_str(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  std::fprintf(out, "\n'stridecam <command> --help' describes a command's options.\n");
}

}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

void print_error(std::string_view command, std::string_view message) {
  std::fprintf(stderr, "stridecam %.*s: %.*s\n", static_cast<int>(command.size()), command.data(),
               static_cast<int>(message.size()), message.data());
}

int run_cli(int argc, char** argv) {
  if (argc < 2) {
    print_help(stderr);
    return kExitUsage;
  }
  const std::string_view first = argv[1];
  if (first == "--version" || first == "version") {
    std::printf("stridecam %s\n", STRIDECAM_VERSION);
    return kExitOk;
  }
  if (first == "--help" || first == "-h" || first == "help") {
    print_help(stdout);
    return kExitOk;
  }
  for (const Command& c : kCommands) {
    if (c.name != first) continue;
    for (int i = 2; i < argc; ++i) {
      const std::string_view a = argv[i];
      if (a == "--help" || a == "-h") {
        std::printf("usage: stridecam %.*s %.*s\n\n%.*s\n", static_cast<int>(c.name.size()),
                    c.name.data(), static_cast<int>(c.synopsis.size()), c.synopsis.data(),
                    static_cast<int>(c.summary.size()), c.summary.data());
        return kExitOk;
      }
    }
    return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "stridecam: unknown command '%s' (see 'stridecam --help')\n", argv[1]);
  return kExitUsage;
}

}  // namespace stridecam::cli
