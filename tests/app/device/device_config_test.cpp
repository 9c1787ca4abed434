#include "app/device/device_config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "board/rpi5/board_constants.hpp"

namespace stridecam::device {
namespace {

TEST(DeviceConfig, ParsesKeysCommentsAndBoardDefaults) {
  auto c = parse_device_config(
      "# comment\n"
      "board = rpi5\n"
      "session_dir = /tmp/s   # trailing comment\n"
      "button_line =\n"
      "led_line = 22\n"
      "long_press_ms = 3000\n"
      "button_active_low = false\n",
      "test.conf");
  ASSERT_TRUE(c.is_ok()) << c.status().message();
  EXPECT_EQ(c->board, "rpi5");
  EXPECT_EQ(c->session_dir, "/tmp/s");
  EXPECT_EQ(c->long_press_ms, 3000);
  EXPECT_FALSE(c->button_active_low);
  apply_board_defaults(c.value(), board::rpi5::kProfile);
  EXPECT_EQ(c->gpio_chip, "pinctrl-rp1");
  EXPECT_EQ(c->button_line, 17) << "empty value: the board's default";
  EXPECT_EQ(c->led_line, 22) << "a set value wins over the board's";
  EXPECT_EQ(c->camera_width, 768);
  EXPECT_EQ(c->serial_device, "/dev/serial0");
}

TEST(DeviceConfig, ErrorsNameTheLine) {
  auto unknown = parse_device_config("board = rpi4\nbuton_line = 3\n", "x.conf");
  ASSERT_FALSE(unknown.is_ok());
  EXPECT_EQ(std::string(unknown.status().message()), "x.conf:2: unknown key 'buton_line'");
  auto bad = parse_device_config("debounce_ms = fast\n", "x.conf");
  EXPECT_EQ(std::string(bad.status().message()), "x.conf:1: bad value for 'debounce_ms'");
  EXPECT_FALSE(parse_device_config("board = rpi3\n", "x.conf").is_ok());
  EXPECT_FALSE(parse_device_config("just words\n", "x.conf").is_ok());
}

TEST(DeviceConfig, TheShippedConfigFileParsesToTheBuiltInDefaults) {
  auto shipped = load_device_config(STRIDECAM_SOURCE_DIR "/board/stridecam.conf");
  ASSERT_TRUE(shipped.is_ok()) << shipped.status().message();
  EXPECT_EQ(format_device_config(shipped.value()), format_device_config(DeviceConfig{}));
}

TEST(DeviceConfig, ADirectoryIsRefusedNotReadAsEmpty) {
  auto dir = load_device_config(STRIDECAM_SOURCE_DIR "/board");
  ASSERT_FALSE(dir.is_ok());
  EXPECT_EQ(std::string(dir.status().message()),
            "config file '" STRIDECAM_SOURCE_DIR "/board' is a directory, not a file");
}

TEST(DeviceConfig, FormattedConfigReadsBackTheSame) {
  DeviceConfig c;
  apply_board_defaults(c, board::rpi5::kProfile);
  auto again = parse_device_config(format_device_config(c), "formatted");
  ASSERT_TRUE(again.is_ok()) << again.status().message();
  EXPECT_EQ(format_device_config(again.value()), format_device_config(c));
}

// Both found by tests/fuzz/device_config_fuzz.
TEST(DeviceConfig, AValueWithAControlCharacterIsABadValue) {
  const std::string with_nul("session_dir = /var/lib/st\0ridecam\n", 34);
  auto c = parse_device_config(with_nul, "x.conf");
  ASSERT_FALSE(c.is_ok()) << "the path opened would stop at the NUL";
  EXPECT_NE(c.status().message().find("x.conf:1: bad value for 'session_dir'"), std::string::npos)
      << c.status().message();
  EXPECT_FALSE(parse_device_config("gpio_chip = chip\x1b[0m\n", "x.conf").is_ok());
  EXPECT_TRUE(parse_device_config("session_dir = /srv/run\tlog\n", "x.conf").is_ok());
}

TEST(DeviceConfig, ALongPathIsRecordedWhole) {
  DeviceConfig c;
  apply_board_defaults(c, board::rpi5::kProfile);
  c.session_dir = "/srv/" + std::string(3000, 's');
  auto again = parse_device_config(format_device_config(c), "formatted");
  ASSERT_TRUE(again.is_ok()) << again.status().message();
  EXPECT_EQ(again->session_dir, c.session_dir);
}

}  // namespace
}  // namespace stridecam::device
