// Lists the GPIO chips libgpiod can open (/dev/gpiochipN). The button and LED
// drivers take their lines from one of these.
#pragma once

#include <string>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam {

struct GpioChipDescription {
  std::string path;   // /dev/gpiochip0
  std::string label;  // e.g. "pinctrl-bcm2711" (Pi 4), "pinctrl-rp1" (Pi 5)
  unsigned lines = 0;
};

// `dev_dir` is where to look; tests point it at a folder of their own.
std::vector<GpioChipDescription> list_gpio_chips(const std::string& dev_dir = "/dev");

}  // namespace stridecam
