// Each supported board's constants (PX4's boards/ habit): where the button,
// LED and serial bridge are wired, and which camera mode the pipeline uses.
// The values themselves live in rpi4/ and rpi5/; this picks one.
#pragma once

#include <string>
#include <string_view>

namespace stridecam::board {

struct BoardProfile {
  std::string_view name;          // "rpi4", "rpi5": the config file's `board =`
  std::string_view model_prefix;  // how /proc/device-tree/model starts on it
  std::string_view gpio_chip;     // label of the 40-pin header's GPIO chip
  unsigned button_line = 0;       // BCM GPIO numbers (header pins in the README)
  unsigned led_line = 0;
  std::string_view uart_device;   // the header UART on GPIO 14/15
  std::string_view camera_model;  // sensor the defaults are for
  int sensor_width = 0;           // sensor mode (binned, full field of view)
  int sensor_height = 0;
  int output_width = 0;  // the ISP's scaled luma stream the pipeline reads
  int output_height = 0;
  double fps = 0.0;
};

// The profile named `name` ("rpi4", "rpi5"), or nullptr.
const BoardProfile* find_board(std::string_view name);
// The board this runs on, from the device tree's model string; nullptr when
// it is not a supported Raspberry Pi.
const BoardProfile* detect_board(const std::string& model_path = "/proc/device-tree/model");

}  // namespace stridecam::board
