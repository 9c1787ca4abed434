#include "drivers/serial/fake_serial_port.hpp"

#include <algorithm>

namespace stridecam::drivers {

FakeSerialPort::FakeSerialPort(std::uint32_t baud, std::size_t capacity_bytes,
                               std::size_t bytes_per_write)
    : baud_(baud), bytes_per_write_(bytes_per_write), written_(capacity_bytes) {}

Status FakeSerialPort::open() {
  if (!plugged_) return Status::error(StatusCode::kNotFound, "fake serial port is unplugged");
  open_ = true;
  ++open_count_;
  return Status::ok();
}

Result<std::size_t> FakeSerialPort::write_some(std::span<const std::uint8_t> bytes) {
  if (!open_) return Status::error(StatusCode::kFailedPrecondition, "serial port is not open");
  if (!plugged_) {
    open_ = false;
    return Status::error(StatusCode::kUnavailable, "fake serial port went away");
  }
  const std::size_t accepted = std::min(bytes.size(), bytes_per_write_);
  const std::size_t stored = std::min(accepted, written_.size() - written_size_);
  std::copy_n(bytes.begin(), stored, written_.begin() + static_cast<std::ptrdiff_t>(written_size_));
  written_size_ += stored;
  dropped_on_full_ += accepted - stored;
  return accepted;
}

Result<std::size_t> FakeSerialPort::read_some(std::span<std::uint8_t> out) {
  if (!open_) return Status::error(StatusCode::kFailedPrecondition, "serial port is not open");
  if (!plugged_) {
    open_ = false;
    return Status::error(StatusCode::kUnavailable, "fake serial port went away");
  }
  const std::size_t count = std::min(out.size(), incoming_.size() - incoming_read_);
  std::copy_n(incoming_.begin() + static_cast<std::ptrdiff_t>(incoming_read_), count, out.begin());
  incoming_read_ += count;
  return count;
}

Status FakeSerialPort::wait_writable(int /*timeout_ms*/) {
  if (!plugged_) {
    open_ = false;
    return Status::error(StatusCode::kUnavailable, "fake serial port went away");
  }
  return Status::ok();
}

Status FakeSerialPort::wait_readable(int timeout_ms) {
  return wait_writable(timeout_ms);
}

void FakeSerialPort::unplug() {
  plugged_ = false;
}
void FakeSerialPort::replug() {
  plugged_ = true;
}

void FakeSerialPort::queue_incoming(std::span<const std::uint8_t> bytes) {
  incoming_.insert(incoming_.end(), bytes.begin(), bytes.end());
}

}  // namespace stridecam::drivers
