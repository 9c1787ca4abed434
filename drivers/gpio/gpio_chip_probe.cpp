#include "drivers/gpio/gpio_chip_probe.hpp"

#include <gpiod.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace stridecam {

std::vector<GpioChipDescription> list_gpio_chips(const std::string& dev_dir) {
  std::vector<GpioChipDescription> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dev_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("gpiochip", 0) != 0) continue;
    gpiod_chip* chip = gpiod_chip_open(entry.path().c_str());
    if (chip == nullptr) continue;  // not a GPIO character device
    out.push_back({entry.path().string(), gpiod_chip_label(chip), gpiod_chip_num_lines(chip)});
    gpiod_chip_close(chip);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

}  // namespace stridecam
