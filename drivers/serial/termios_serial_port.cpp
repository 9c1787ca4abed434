#include "drivers/serial/termios_serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>

namespace stridecam::drivers {
namespace {

struct BaudCode {
  std::uint32_t baud;
  speed_t code;
};

constexpr BaudCode kBaudCodes[] = {
    {9600, B9600},     {19200, B19200},   {38400, B38400},   {57600, B57600},   {115200, B115200},
    {230400, B230400}, {460800, B460800}, {500000, B500000}, {576000, B576000}, {921600, B921600},
};

bool baud_code(std::uint32_t baud, speed_t& code) {
  for (const BaudCode& entry : kBaudCodes) {
    if (entry.baud == baud) {
      code = entry.code;
      return true;
    }
  }
  return false;
}

}  // namespace

bool is_supported_baud(std::uint32_t baud) {
  speed_t code;
  return baud_code(baud, code);
}

TermiosSerialPort::TermiosSerialPort(const char* path, std::uint32_t baud) : baud_(baud) {
  const std::size_t length = std::strlen(path);
  path_too_long_ = length > kMaxPathLength;
  if (!path_too_long_) std::memcpy(path_.data(), path, length + 1);
}

TermiosSerialPort::~TermiosSerialPort() {
  close();
}

Status TermiosSerialPort::open() {
  close();
  speed_t speed;
  if (!baud_code(baud_, speed)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "baud rate %u is not supported (use 9600, 19200, 38400, 57600, 115200, "
                         "230400, 460800, 500000, 576000 or 921600)",
                         baud_);
  }
  if (path_too_long_) {
    return Status::error(StatusCode::kInvalidArgument, "serial port path is too long");
  }
  const int fd = ::open(path_.data(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error_number = errno;
    return Status::error(error_number == ENOENT ? StatusCode::kNotFound : StatusCode::kUnavailable,
                         "cannot open serial port %s: %s", path_.data(),
                         std::strerror(error_number));
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    const int error_number = errno;
    ::close(fd);
    return Status::error(StatusCode::kInvalidArgument, "%s is not a serial port: %s", path_.data(),
                         std::strerror(error_number));
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  // VMIN 1 with O_NONBLOCK: "no data" is EAGAIN, so a 0-byte read means hang-up.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0 ||
      ::tcsetattr(fd, TCSANOW, &tio) != 0) {
    const int error_number = errno;
    ::close(fd);
    return Status::error(StatusCode::kUnavailable, "cannot configure serial port %s: %s",
                         path_.data(), std::strerror(error_number));
  }
  fd_ = fd;
  return Status::ok();
}

void TermiosSerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status TermiosSerialPort::device_gone(const char* operation, int error_number) {
  close();
  return Status::error(StatusCode::kUnavailable, "serial port %s went away (%s: %s)", path_.data(),
                       operation, std::strerror(error_number));
}

Result<std::size_t> TermiosSerialPort::write_some(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) return Status::error(StatusCode::kFailedPrecondition, "serial port is not open");
  for (;;) {
    const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
    if (written >= 0) return static_cast<std::size_t>(written);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return std::size_t{0};
    return device_gone("write", errno);
  }
}

Result<std::size_t> TermiosSerialPort::read_some(std::span<std::uint8_t> out) {
  if (fd_ < 0) return Status::error(StatusCode::kFailedPrecondition, "serial port is not open");
  for (;;) {
    const ssize_t got = ::read(fd_, out.data(), out.size());
    if (got > 0) return static_cast<std::size_t>(got);
    if (got == 0)
      return out.empty() ? std::size_t{0} : Result<std::size_t>(device_gone("read", EIO));
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return std::size_t{0};
    return device_gone("read", errno);
  }
}

Status TermiosSerialPort::wait_for(short events, int timeout_ms) {
  if (fd_ < 0) return Status::error(StatusCode::kFailedPrecondition, "serial port is not open");
  pollfd entry{fd_, events, 0};
  const int ready = ::poll(&entry, 1, timeout_ms);
  if (ready < 0) {
    if (errno == EINTR) return Status::ok();
    return device_gone("poll", errno);
  }
  if (ready > 0 && (entry.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 &&
      (entry.revents & events) == 0) {
    return device_gone("poll", EIO);
  }
  return Status::ok();
}

Status TermiosSerialPort::wait_writable(int timeout_ms) {
  return wait_for(POLLOUT, timeout_ms);
}
Status TermiosSerialPort::wait_readable(int timeout_ms) {
  return wait_for(POLLIN, timeout_ms);
}

}  // namespace stridecam::drivers
