#include "drivers/gpio/gpiod_button.hpp"

#include <gpiod.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "drivers/gpio/monotonic_clock.hpp"

namespace stridecam {

Result<gpiod_chip*> open_gpio_chip(const std::string& chip, const char* purpose) {
  gpiod_chip* handle = gpiod_chip_open_lookup(chip.c_str());
  if (handle != nullptr) return handle;
  if (errno == EACCES || errno == EPERM) {
    return Status::error(StatusCode::kUnavailable,
                         "no access to GPIO chip '%s' for %s (is the user in group 'gpio'?)",
                         chip.c_str(), purpose);
  }
  return Status::error(StatusCode::kNotFound,
                       "no GPIO chip '%s' found for %s (see 'stridecam devices')", chip.c_str(),
                       purpose);
}

Result<std::unique_ptr<GpiodButton>> GpiodButton::open(const GpioLineSettings& settings) {
  auto chip = open_gpio_chip(settings.chip, "the start button");
  if (!chip) return chip.status();
  std::unique_ptr<GpiodButton> button(new GpiodButton());
  button->chip_ = chip.value();
  button->active_low_ = settings.active_low;
  button->line_ = gpiod_chip_get_line(button->chip_, settings.line_offset);
  if (button->line_ == nullptr) {
    return Status::error(StatusCode::kNotFound,
                         "GPIO chip '%s' has no line %u for the start button",
                         settings.chip.c_str(), settings.line_offset);
  }
  const int bias = settings.active_low ? GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP
                                       : GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN;
  if (gpiod_line_request_both_edges_events_flags(button->line_, settings.consumer, bias) != 0) {
    return Status::error(StatusCode::kUnavailable, "cannot watch GPIO %u for the start button: %s",
                         settings.line_offset, std::strerror(errno));
  }
  return button;
}

GpiodButton::~GpiodButton() {
  if (line_ != nullptr) gpiod_line_release(line_);
  if (chip_ != nullptr) gpiod_chip_close(chip_);
}

bool GpiodButton::pop_buffered(ButtonEdge& edge) {
  if (buffered_next_ == buffered_count_) return false;
  edge = buffered_[buffered_next_++];
  return true;
}

Result<bool> GpiodButton::wait_edge(std::int64_t timeout_ns, ButtonEdge& edge) {
  if (pop_buffered(edge)) return true;
  if (timeout_ns < 0) timeout_ns = 0;
  const timespec timeout{static_cast<time_t>(timeout_ns / 1'000'000'000),
                         static_cast<long>(timeout_ns % 1'000'000'000)};
  const int ready = gpiod_line_event_wait(line_, &timeout);
  if (ready < 0) {
    return Status::error(StatusCode::kIoError, "start button: %s", std::strerror(errno));
  }
  if (ready == 0) return false;
  std::array<gpiod_line_event, 16> events{};
  const int n =
      gpiod_line_event_read_multiple(line_, events.data(), static_cast<unsigned>(events.size()));
  if (n < 0) return Status::error(StatusCode::kIoError, "start button: %s", std::strerror(errno));
  const std::int64_t now_ns = SteadyClock().now_ns();
  buffered_next_ = buffered_count_ = 0;
  for (int i = 0; i < n; ++i) {
    std::int64_t t =
        static_cast<std::int64_t>(events[i].ts.tv_sec) * 1'000'000'000 + events[i].ts.tv_nsec;
    // Kernels before 5.7 stamp events with CLOCK_REALTIME: fall back to now.
    if (t > now_ns || now_ns - t > 1'000'000'000) t = now_ns;
    const bool rising = events[i].event_type == GPIOD_LINE_EVENT_RISING_EDGE;
    buffered_[buffered_count_++] = {rising != active_low_, t};
  }
  return pop_buffered(edge);
}

Result<bool> GpiodButton::read_pressed() {
  const int value = gpiod_line_get_value(line_);
  if (value < 0)
    return Status::error(StatusCode::kIoError, "start button: %s", std::strerror(errno));
  return (value != 0) != active_low_;
}

}  // namespace stridecam
