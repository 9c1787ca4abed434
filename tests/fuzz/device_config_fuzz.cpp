// Fuzz target: the device configuration (/etc/stridecam.conf, `stridecam
// run`). Invariants: no crash; a config that parses, with the board's
// defaults filled in as `run` does, formats into text (the config.txt of
// every session) that parses back to the same values.
#include <cstdint>
#include <string_view>

#include "app/device/device_config.hpp"
#include "board/board_profile.hpp"
#include "board/rpi4/board_constants.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using stridecam::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto config = stridecam::device::parse_device_config(text, "fuzz.conf");
  if (!config) return 0;
  const stridecam::board::BoardProfile* board = stridecam::board::find_board(config->board);
  stridecam::device::apply_board_defaults(
      config.value(), board != nullptr ? *board : stridecam::board::rpi4::kProfile);
  const std::string formatted = stridecam::device::format_device_config(config.value());
  auto again = stridecam::device::parse_device_config(formatted, "formatted");
  require(again.is_ok());
  require(stridecam::device::format_device_config(again.value()) == formatted);
  return 0;
}
