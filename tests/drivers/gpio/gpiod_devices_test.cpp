// The libgpiod drivers against a machine's real /dev: without the named chip
// they must say which device is missing (the message `stridecam run` prints).
#include <gtest/gtest.h>

#include <string>

#include "drivers/gpio/gpiod_button.hpp"
#include "drivers/gpio/gpiod_led.hpp"

namespace stridecam {
namespace {

TEST(GpiodButton, MissingChipNamesTheButton) {
  auto button = GpiodButton::open({"/nonexistent/gpiochip9", 17, true});
  ASSERT_FALSE(button.is_ok());
  EXPECT_EQ(button.status().code(), StatusCode::kNotFound);
  const std::string message(button.status().message());
  EXPECT_NE(message.find("start button"), std::string::npos) << message;
  EXPECT_NE(message.find("/nonexistent/gpiochip9"), std::string::npos) << message;
}

TEST(GpiodLed, MissingChipNamesTheLed) {
  auto led = GpiodLed::open({"no-such-chip-label", 27, false});
  ASSERT_FALSE(led.is_ok());
  EXPECT_NE(std::string(led.status().message()).find("status LED"), std::string::npos);
}

}  // namespace
}  // namespace stridecam
