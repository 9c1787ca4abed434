// The start/stop button on a GPIO line through libgpiod 1.6: both-edge events
// with the internal pull-up (button between the pin and ground) or pull-down.
// Kernel event timestamps (CLOCK_MONOTONIC since Linux 5.7) are kept, so the
// debouncer sees the true spacing of a burst of bounces read at once.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "drivers/gpio/button_input.hpp"

struct gpiod_chip;
struct gpiod_line;
struct gpiod_line_event;

namespace stridecam {

struct GpioLineSettings {
  std::string chip;          // label ("pinctrl-bcm2711"), name ("gpiochip0") or path
  unsigned line_offset = 0;  // BCM GPIO number on both Pi 4 and Pi 5
  bool active_low = true;    // pressed pulls the line to ground
  const char* consumer = "stridecam";
};

class GpiodButton final : public ButtonInput {
 public:
  // kNotFound names the chip or line that is missing; kUnavailable when the
  // line is held by another program or access is denied.
  static Result<std::unique_ptr<GpiodButton>> open(const GpioLineSettings& settings);
  ~GpiodButton() override;
  GpiodButton(const GpiodButton&) = delete;
  GpiodButton& operator=(const GpiodButton&) = delete;

  Result<bool> wait_edge(std::int64_t timeout_ns, ButtonEdge& edge) override;
  Result<bool> read_pressed() override;

 private:
  GpiodButton() = default;
  bool pop_buffered(ButtonEdge& edge);

  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  bool active_low_ = true;
  std::array<ButtonEdge, 16> buffered_{};
  std::size_t buffered_next_ = 0, buffered_count_ = 0;
};

// Opens the chip named by `chip` (label, name or path); the message says which
// device the line was for ("the start button", "the status LED").
Result<gpiod_chip*> open_gpio_chip(const std::string& chip, const char* purpose);

}  // namespace stridecam
