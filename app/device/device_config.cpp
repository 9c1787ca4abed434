#include "app/device/device_config.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stridecam::device {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool parse_int(std::string_view v, int lo, int hi, int& out) {
  int value = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
  if (ec != std::errc() || end != v.data() + v.size() || value < lo || value > hi) return false;
  out = value;
  return true;
}

bool parse_double(std::string_view v, double lo, double hi, double& out) {
  double value = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
  if (ec != std::errc() || end != v.data() + v.size() || value < lo || value > hi) return false;
  out = value;
  return true;
}

bool parse_bool(std::string_view v, bool& out) {
  if (v == "true" || v == "yes" || v == "1") return out = true, true;
  if (v == "false" || v == "no" || v == "0") return out = false, true;
  return false;
}

// Sets one key; false on a bad value, unknown_key set when the key is not ours.
bool set_key(DeviceConfig& c, std::string_view key, std::string_view v, bool& unknown_key) {
  unknown_key = false;
  const bool empty = v.empty();
  if (key == "board") {
    if (v != "auto" && board::find_board(v) == nullptr) return false;
    c.board = v;
    return true;
  }
  if (key == "session_dir") return !empty && (c.session_dir = v, true);
  if (key == "flush_period_ms") return parse_int(v, 50, 10000, c.flush_period_ms);
  if (key == "camera_width") return empty || parse_int(v, 16, 8192, c.camera_width);
  if (key == "camera_height") return empty || parse_int(v, 16, 8192, c.camera_height);
  if (key == "camera_fps") return empty || parse_double(v, 1, 1000, c.camera_fps);
  if (key == "exposure_settle_frames") return parse_int(v, 0, 1000, c.exposure_settle_frames);
  if (key == "gpio_chip") return c.gpio_chip = v, true;
  if (key == "button_line") return empty || parse_int(v, 0, 1023, c.button_line);
  if (key == "button_active_low") return parse_bool(v, c.button_active_low);
  if (key == "led_line") return empty || parse_int(v, 0, 1023, c.led_line);
  if (key == "led_active_low") return parse_bool(v, c.led_active_low);
  if (key == "debounce_ms") return parse_int(v, 1, 500, c.debounce_ms);
  if (key == "long_press_ms") return parse_int(v, 200, 30000, c.long_press_ms);
  if (key == "serial_device") return c.serial_device = v, true;
  if (key == "serial_baud") return parse_int(v, 9600, 921600, c.serial_baud);
  if (key == "background_frames") return parse_int(v, 10, 1200, c.background_frames);
  if (key == "model_frames") return parse_int(v, 1, 10000, c.model_frames);
  if (key == "camera_stall_ms") return parse_int(v, 100, 60000, c.camera_stall_ms);
  unknown_key = true;
  return false;
}

}  // namespace

Result<DeviceConfig> parse_device_config(std::string_view text, const std::string& source) {
  DeviceConfig config;
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      return Status::error(StatusCode::kInvalidArgument, "%s:%d: expected 'key = value'",
                           source.c_str(), line_number);
    }
    const std::string_view key = trim(line.substr(0, eq));
    const std::string_view value = trim(line.substr(eq + 1));
    bool unknown = false;
    // A control character (a NUL above all) would cut the path the program
    // opens, and the config.txt recorded with a session, short of the value.
    const bool control = std::any_of(value.begin(), value.end(), [](char ch) {
      return (static_cast<unsigned char>(ch) < 0x20 && ch != '\t') || ch == 0x7F;
    });
    if (control || !set_key(config, key, value, unknown)) {
      return Status::error(StatusCode::kInvalidArgument, "%s:%d: %s '%.*s'", source.c_str(),
                           line_number, unknown ? "unknown key" : "bad value for",
                           static_cast<int>(key.size()), key.data());
    }
  }
  return config;
}

Result<DeviceConfig> load_device_config(const std::string& path) {
  // An ifstream opens a directory and reads it as an empty file: the defaults.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Status::error(StatusCode::kNotFound, "config file '%s' is a directory, not a file",
                         path.c_str());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return Status::error(StatusCode::kNotFound, "cannot read config file '%s'", path.c_str());
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad())
    return Status::error(StatusCode::kIoError, "cannot read config file '%s'", path.c_str());
  return parse_device_config(text.str(), path);
}

void apply_board_defaults(DeviceConfig& c, const board::BoardProfile& p) {
  c.board = p.name;
  if (c.camera_width == 0) c.camera_width = p.output_width;
  if (c.camera_height == 0) c.camera_height = p.output_height;
  if (c.camera_fps == 0) c.camera_fps = p.fps;
  if (c.gpio_chip.empty()) c.gpio_chip = p.gpio_chip;
  if (c.button_line < 0) c.button_line = static_cast<int>(p.button_line);
  if (c.led_line < 0) c.led_line = static_cast<int>(p.led_line);
  if (c.serial_device.empty()) c.serial_device = p.uart_device;
}

std::string format_device_config(const DeviceConfig& c) {
  // Sized by a first pass: a long path is recorded whole, never cut.
  const auto print = [&c](char* out, std::size_t capacity) {
    return std::snprintf(
        out, capacity,
        "board = %s\nsession_dir = %s\nflush_period_ms = %d\ncamera_width = %d\n"
        "camera_height = %d\ncamera_fps = %g\nexposure_settle_frames = %d\n"
        "gpio_chip = %s\nbutton_line = %d\nbutton_active_low = %s\nled_line = %d\n"
        "led_active_low = %s\ndebounce_ms = %d\nlong_press_ms = %d\nserial_device = %s\n"
        "serial_baud = %d\nbackground_frames = %d\nmodel_frames = %d\n"
        "camera_stall_ms = %d\n",
        c.board.c_str(), c.session_dir.c_str(), c.flush_period_ms, c.camera_width, c.camera_height,
        c.camera_fps, c.exposure_settle_frames, c.gpio_chip.c_str(), c.button_line,
        c.button_active_low ? "true" : "false", c.led_line, c.led_active_low ? "true" : "false",
        c.debounce_ms, c.long_press_ms, c.serial_device.c_str(), c.serial_baud, c.background_frames,
        c.model_frames, c.camera_stall_ms);
  };
  const int length = print(nullptr, 0);
  if (length <= 0) return {};
  std::string text(static_cast<std::size_t>(length), '\0');
  print(text.data(), text.size() + 1);
  return text;
}

}  // namespace stridecam::device
