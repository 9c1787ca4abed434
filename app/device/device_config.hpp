// The configuration `stridecam run` reads (board/stridecam.conf documents
// every key and its default): `key = value` lines, '#' comments, an empty
// value meaning "the board's default". Unknown keys and bad values are errors
// naming the line, so a typo never silently falls back to a default.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "algo/core/status.hpp"
#include "board/board_profile.hpp"

namespace stridecam::device {

struct DeviceConfig {
  std::string board = "auto";  // auto | rpi4 | rpi5
  // Storage.
  std::string session_dir = "/var/lib/stridecam/sessions";
  int flush_period_ms = 500;
  // Camera (0: the board's default).
  int camera_width = 0;
  int camera_height = 0;
  double camera_fps = 0;
  int exposure_settle_frames = 15;
  // Button and LED (empty / -1: the board's default).
  std::string gpio_chip;
  int button_line = -1;
  bool button_active_low = true;
  int led_line = -1;
  bool led_active_low = false;
  int debounce_ms = 30;
  int long_press_ms = 2000;
  // Serial link to the phone (empty: the board's default; "none": no link).
  std::string serial_device;
  int serial_baud = 115200;
  // Tracking: frames the empty-treadmill background is learned from.
  int background_frames = 120;
  int model_frames = 10;  // ignored (the tracker generates its model); older files parse
  int camera_stall_ms = 3000;
};

// Parses config text; `source` names it in messages ("/etc/stridecam.conf").
Result<DeviceConfig> parse_device_config(std::string_view text, const std::string& source);
Result<DeviceConfig> load_device_config(const std::string& path);

// Fills every board-default field from `profile`.
void apply_board_defaults(DeviceConfig& config, const board::BoardProfile& profile);
// The effective configuration as config-file text (recorded with each session).
std::string format_device_config(const DeviceConfig& config);

}  // namespace stridecam::device
