// Telling the service manager how the service is doing: systemd's notify
// protocol (sd_notify(3)) spoken directly — one datagram per message to the
// unix socket named by $NOTIFY_SOCKET — so the board needs no libsystemd.
// Without $NOTIFY_SOCKET (run by hand, tests) every call does nothing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "algo/core/status.hpp"

namespace stridecam {

class ServiceNotifier {
 public:
  virtual ~ServiceNotifier() = default;
  virtual void ready() = 0;                        // READY=1
  virtual void watchdog() = 0;                     // WATCHDOG=1
  virtual void status(std::string_view text) = 0;  // STATUS=...
  virtual void stopping() = 0;                     // STOPPING=1
  // How often watchdog() must be called (half of $WATCHDOG_USEC), 0 when off.
  virtual std::int64_t watchdog_period_ns() const = 0;
};

class NullServiceNotifier final : public ServiceNotifier {
 public:
  void ready() override {}
  void watchdog() override {}
  void status(std::string_view) override {}
  void stopping() override {}
  std::int64_t watchdog_period_ns() const override { return 0; }
};

class SdNotifier final : public ServiceNotifier {
 public:
  // Reads $NOTIFY_SOCKET, $WATCHDOG_USEC and $WATCHDOG_PID from the environment.
  static SdNotifier from_environment();
  SdNotifier(std::string socket_path, std::int64_t watchdog_usec);
  ~SdNotifier() override;
  SdNotifier(SdNotifier&& other) noexcept;
  SdNotifier(const SdNotifier&) = delete;
  SdNotifier& operator=(const SdNotifier&) = delete;
  SdNotifier& operator=(SdNotifier&&) = delete;

  void ready() override { (void)send("READY=1"); }
  void watchdog() override { (void)send("WATCHDOG=1"); }
  void status(std::string_view text) override;
  void stopping() override { (void)send("STOPPING=1"); }
  std::int64_t watchdog_period_ns() const override { return watchdog_period_ns_; }

  bool enabled() const { return !socket_path_.empty(); }
  // Sends one notify datagram; ok (doing nothing) when disabled.
  Status send(std::string_view message);

 private:
  std::string socket_path_;  // '@' first: Linux abstract namespace
  std::int64_t watchdog_period_ns_ = 0;
  int fd_ = -1;
};

}  // namespace stridecam
