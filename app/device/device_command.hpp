// `stridecam run [--config FILE]`: the board service's entry point. Waits for
// the start button, runs sessions (learn the background, generate the model,
// track, record, stream) until SIGTERM/SIGINT. Exits 1 at once, with one line
// per missing device, when the camera, button or LED cannot be opened.
#pragma once

namespace stridecam::device {

inline constexpr const char* kDefaultConfigPath = "/etc/stridecam/stridecam.conf";

int run_device_command(int argc, char** argv);

}  // namespace stridecam::device
