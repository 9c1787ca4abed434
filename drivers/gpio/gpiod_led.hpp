// The status LED on a GPIO output line through libgpiod 1.6 (LED with its
// resistor from the pin to ground: high = on).
#pragma once

#include <memory>

#include "drivers/gpio/gpiod_button.hpp"
#include "drivers/gpio/led_output.hpp"

namespace stridecam {

class GpiodLed final : public LedOutput {
 public:
  static Result<std::unique_ptr<GpiodLed>> open(const GpioLineSettings& settings);
  ~GpiodLed() override;
  GpiodLed(const GpiodLed&) = delete;
  GpiodLed& operator=(const GpiodLed&) = delete;

  Status set(bool on) override;

 private:
  GpiodLed() = default;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  bool active_low_ = false;
};

}  // namespace stridecam
