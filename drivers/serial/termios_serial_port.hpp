// SerialPort on a Linux tty through termios: raw mode, 8N1, no flow control,
// O_NONBLOCK, the requested baud rate. A vanished device (EIO, ENXIO, ENODEV,
// hangup) closes the port; open() succeeds again once the path is back, so an
// unplugged and replugged USB-serial adapter resumes.
#pragma once

#include <array>

#include "drivers/serial/serial_port.hpp"

namespace stridecam::drivers {

class TermiosSerialPort final : public SerialPort {
 public:
  static constexpr std::size_t kMaxPathLength = 255;

  // Copies the path; an over-long path makes open() fail.
  TermiosSerialPort(const char* path, std::uint32_t baud);
  ~TermiosSerialPort() override;
  TermiosSerialPort(const TermiosSerialPort&) = delete;
  TermiosSerialPort& operator=(const TermiosSerialPort&) = delete;

  Status open() override;
  void close() override;
  bool is_open() const override { return fd_ >= 0; }
  std::uint32_t baud() const override { return baud_; }
  Result<std::size_t> write_some(std::span<const std::uint8_t> bytes) override;
  Result<std::size_t> read_some(std::span<std::uint8_t> out) override;
  Status wait_writable(int timeout_ms) override;
  Status wait_readable(int timeout_ms) override;

  const char* path() const { return path_.data(); }

 private:
  Status device_gone(const char* operation, int error_number);
  Status wait_for(short events, int timeout_ms);

  std::array<char, kMaxPathLength + 1> path_{};
  bool path_too_long_ = false;
  std::uint32_t baud_;
  int fd_ = -1;
};

}  // namespace stridecam::drivers
