// Entry points of the sub-commands, one file each in app/cli/.
#pragma once

namespace stridecam::cli {

int run_analyze_command(int argc, char** argv);
int run_devices_command(int argc, char** argv);

}  // namespace stridecam::cli
