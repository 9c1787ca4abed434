#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "board/systemd/service_notifier.hpp"

namespace stridecam {

SdNotifier SdNotifier::from_environment() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  const char* usec = std::getenv("WATCHDOG_USEC");
  const char* pid = std::getenv("WATCHDOG_PID");
  std::int64_t watchdog_usec = usec != nullptr ? std::strtoll(usec, nullptr, 10) : 0;
  // The watchdog is meant for us only when WATCHDOG_PID is unset or ours.
  if (pid != nullptr && std::strtoll(pid, nullptr, 10) != static_cast<long long>(::getpid()))
    watchdog_usec = 0;
  return SdNotifier(socket != nullptr ? socket : "", watchdog_usec);
}

SdNotifier::SdNotifier(std::string socket_path, std::int64_t watchdog_usec)
    : socket_path_(std::move(socket_path)),
      watchdog_period_ns_(watchdog_usec > 0 ? watchdog_usec * 1000 / 2 : 0) {
  if (socket_path_.empty()) return;
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
}

SdNotifier::SdNotifier(SdNotifier&& other) noexcept
    : socket_path_(std::move(other.socket_path_)),
      watchdog_period_ns_(other.watchdog_period_ns_),
      fd_(other.fd_) {
  other.fd_ = -1;
  other.socket_path_.clear();
}

SdNotifier::~SdNotifier() {
  if (fd_ >= 0) ::close(fd_);
}

void SdNotifier::status(std::string_view text) {
  char message[256];
  const int n = std::snprintf(message, sizeof message, "STATUS=%.*s", static_cast<int>(text.size()),
                              text.data());
  if (n > 0) (void)send({message, std::min(sizeof message - 1, static_cast<std::size_t>(n))});
}

Status SdNotifier::send(std::string_view message) {
  if (socket_path_.empty()) return Status::ok();
  if (fd_ < 0) return Status::error(StatusCode::kIoError, "no notify socket");
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (socket_path_.size() >= sizeof address.sun_path) {
    return Status::error(StatusCode::kInvalidArgument, "NOTIFY_SOCKET path too long");
  }
  std::memcpy(address.sun_path, socket_path_.data(), socket_path_.size());
  if (address.sun_path[0] == '@') address.sun_path[0] = '\0';
  const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + socket_path_.size());
  if (::sendto(fd_, message.data(), message.size(), MSG_NOSIGNAL,
               reinterpret_cast<const sockaddr*>(&address), length) < 0) {
    return Status::error(StatusCode::kIoError, "sd_notify: %s", std::strerror(errno));
  }
  return Status::ok();
}

}  // namespace stridecam
