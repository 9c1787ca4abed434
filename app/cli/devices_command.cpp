// `stridecam devices`: what the device's hardware looks like from here — the
// first thing to run on a freshly built board.
#include <cstdio>

#include "app/cli/command_table.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/option_parser.hpp"
#include "drivers/camera/libcamera_probe.hpp"
#include "drivers/gpio/gpio_chip_probe.hpp"

namespace stridecam::cli {

int run_devices_command(int argc, char** argv) {
  if (auto parsed = parse_options(argc, argv, {}); !parsed || !parsed->positional.empty()) {
    print_error("devices", parsed ? "takes no arguments" : parsed.status().message());
    return kExitUsage;
  }
  auto cameras = list_cameras();
  if (!cameras) {
    print_error("devices", cameras.status().message());
    return kExitFailure;
  }
  std::printf("cameras (libcamera):\n");
  if (cameras->empty()) std::printf("  none found\n");
  for (const auto& c : cameras.value()) {
    std::printf("  %s%s%s\n", c.id.c_str(), c.model.empty() ? "" : "  model ", c.model.c_str());
  }
  const auto chips = list_gpio_chips();
  std::printf("GPIO chips (libgpiod):\n");
  if (chips.empty()) std::printf("  none found\n");
  for (const auto& g : chips)
    std::printf("  %s  %s, %u lines\n", g.path.c_str(), g.label.c_str(), g.lines);
  return kExitOk;
}

}  // namespace stridecam::cli
