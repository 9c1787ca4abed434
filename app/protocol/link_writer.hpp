// The link writer thread: drains a LinkStreamer's queues into a SerialPort,
// control packets first. It frames each packet (COBS + CRC-32, sequence
// number in wire order), paces the bytes to the baud rate (a pty or a
// serial-to-BLE bridge would otherwise swallow them faster than the air
// carries them), and survives the port going away: frames are dropped and
// counted while it is gone, control packets wait in their queue, and the port
// is reopened every reconnect_interval_ms until it is back.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "app/protocol/link_streamer.hpp"
#include "drivers/serial/serial_port.hpp"

namespace stridecam::protocol {

struct LinkWriterConfig {
  bool pace_to_baud = true;
  int reconnect_interval_ms = 250;
};

class LinkWriter {
 public:
  LinkWriter(LinkStreamer& streamer, drivers::SerialPort& port, LinkWriterConfig config = {});
  ~LinkWriter();
  LinkWriter(const LinkWriter&) = delete;
  LinkWriter& operator=(const LinkWriter&) = delete;

  // Opens the port (failure is not fatal: the writer keeps retrying) and
  // starts the thread.
  Status start();
  // Writes what is queued for up to drain_timeout_ms, then stops the thread.
  // Returns true when the queues were empty at the end.
  bool stop(int drain_timeout_ms);

  bool connected() const { return connected_.load(); }

 private:
  using Clock = std::chrono::steady_clock;

  void run();
  bool ensure_open();
  void discard_frames_while_down();
  void note_port_lost();
  // Writes one framed packet; false when the port went away meanwhile.
  bool write_frame(std::span<const std::uint8_t> wire);
  void pace(std::size_t bytes);
  void account_bytes(std::size_t bytes);

  LinkStreamer& streamer_;
  drivers::SerialPort& port_;
  LinkWriterConfig config_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> draining_{false};
  std::atomic<bool> connected_{false};
  Clock::time_point drain_deadline_{};
  Clock::time_point next_open_attempt_{};
  std::uint32_t sequence_ = 0;
  bool needs_delimiter_ = true;
  double pace_tokens_ = 0.0;
  Clock::time_point pace_time_{};
  Clock::time_point rate_window_start_{};
  std::uint64_t rate_window_bytes_ = 0;
};

}  // namespace stridecam::protocol
