// A byte-stream serial device (UART, USB-serial adapter, pty). Non-blocking
// throughout: the link writer must never block the thread that feeds it, and
// a device that goes away (adapter unplugged) is an error value, after which
// open() may be called again until it comes back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "algo/core/status.hpp"

namespace stridecam::drivers {

class SerialPort {
 public:
  virtual ~SerialPort() = default;

  // Opens (or reopens) the device. kNotFound while it is absent.
  virtual Status open() = 0;
  virtual void close() = 0;
  virtual bool is_open() const = 0;
  virtual std::uint32_t baud() const = 0;

  // Accepts what fits now: 0 when the device's buffer is full. An error means
  // the device went away; the port is closed then.
  virtual Result<std::size_t> write_some(std::span<const std::uint8_t> bytes) = 0;
  // Returns what has arrived: 0 when nothing has. Error as for write_some.
  virtual Result<std::size_t> read_some(std::span<std::uint8_t> out) = 0;

  // Waits until write_some (read_some) can make progress or timeout_ms has
  // passed; ok in both cases, an error when the device went away.
  virtual Status wait_writable(int timeout_ms) = 0;
  virtual Status wait_readable(int timeout_ms) = 0;
};

// The baud rates the link supports (9600 to 921600).
bool is_supported_baud(std::uint32_t baud);

}  // namespace stridecam::drivers
