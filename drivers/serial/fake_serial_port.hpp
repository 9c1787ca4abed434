// SerialPort for tests: records what was written into a buffer sized once at
// construction, accepts at most `bytes_per_write` per call (a slow link), and
// can be unplugged and replugged. Reads come from a script given with
// queue_incoming().
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivers/serial/serial_port.hpp"

namespace stridecam::drivers {

class FakeSerialPort final : public SerialPort {
 public:
  FakeSerialPort(std::uint32_t baud, std::size_t capacity_bytes, std::size_t bytes_per_write);

  Status open() override;
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  std::uint32_t baud() const override { return baud_; }
  Result<std::size_t> write_some(std::span<const std::uint8_t> bytes) override;
  Result<std::size_t> read_some(std::span<std::uint8_t> out) override;
  Status wait_writable(int timeout_ms) override;
  Status wait_readable(int timeout_ms) override;

  void unplug();  // the next call fails and open() reports kNotFound
  void replug();
  void queue_incoming(std::span<const std::uint8_t> bytes);

  std::span<const std::uint8_t> written() const { return {written_.data(), written_size_}; }
  std::size_t open_count() const { return open_count_; }
  std::size_t dropped_on_full() const { return dropped_on_full_; }

 private:
  std::uint32_t baud_;
  std::size_t bytes_per_write_;
  std::vector<std::uint8_t> written_;
  std::size_t written_size_ = 0;
  std::size_t dropped_on_full_ = 0;
  std::vector<std::uint8_t> incoming_;
  std::size_t incoming_read_ = 0;
  bool plugged_ = true;
  bool open_ = false;
  std::size_t open_count_ = 0;
};

}  // namespace stridecam::drivers
