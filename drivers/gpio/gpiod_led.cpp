#include "drivers/gpio/gpiod_led.hpp"

#include <gpiod.h>

#include <cerrno>
#include <cstring>

namespace stridecam {

Result<std::unique_ptr<GpiodLed>> GpiodLed::open(const GpioLineSettings& settings) {
  auto chip = open_gpio_chip(settings.chip, "the status LED");
  if (!chip) return chip.status();
  std::unique_ptr<GpiodLed> led(new GpiodLed());
  led->chip_ = chip.value();
  led->active_low_ = settings.active_low;
  led->line_ = gpiod_chip_get_line(led->chip_, settings.line_offset);
  if (led->line_ == nullptr) {
    return Status::error(StatusCode::kNotFound, "GPIO chip '%s' has no line %u for the status LED",
                         settings.chip.c_str(), settings.line_offset);
  }
  if (gpiod_line_request_output(led->line_, settings.consumer, settings.active_low ? 1 : 0) != 0) {
    return Status::error(StatusCode::kUnavailable, "cannot drive GPIO %u for the status LED: %s",
                         settings.line_offset, std::strerror(errno));
  }
  return led;
}

GpiodLed::~GpiodLed() {
  if (line_ != nullptr) {
    gpiod_line_set_value(line_, active_low_ ? 1 : 0);  // leave it dark
    gpiod_line_release(line_);
  }
  if (chip_ != nullptr) gpiod_chip_close(chip_);
}

Status GpiodLed::set(bool on) {
  if (gpiod_line_set_value(line_, on != active_low_ ? 1 : 0) != 0) {
    return Status::error(StatusCode::kIoError, "status LED: %s", std::strerror(errno));
  }
  return Status::ok();
}

}  // namespace stridecam
