#include "app/protocol/link_writer.hpp"

#include <algorithm>
#include <array>

namespace stridecam::protocol {
namespace {

constexpr std::size_t kWriteChunkBytes = 64;  // pacing granularity
constexpr double kMaxBurstBytes = 64.0;       // token-bucket depth
constexpr auto kIdleSleep = std::chrono::milliseconds(1);

}  // namespace

LinkWriter::LinkWriter(LinkStreamer& streamer, drivers::SerialPort& port, LinkWriterConfig config)
    : streamer_(streamer), port_(port), config_(config) {}

LinkWriter::~LinkWriter() {
  stop(0);
}

Status LinkWriter::start() {
  if (running_.load()) return Status::error(StatusCode::kFailedPrecondition, "link writer runs");
  Status opened = port_.open();
  connected_.store(opened.is_ok());
  needs_delimiter_ = true;
  next_open_attempt_ = Clock::now();
  pace_time_ = rate_window_start_ = Clock::now();
  running_.store(true);
  draining_.store(false);
  thread_ = std::thread([this] { run(); });
  return opened;
}

bool LinkWriter::stop(int drain_timeout_ms) {
  if (!thread_.joinable()) return true;
  drain_deadline_ = Clock::now() + std::chrono::milliseconds(drain_timeout_ms);
  draining_.store(true);
  thread_.join();
  running_.store(false);
  return streamer_.control_queue().size() == 0 && streamer_.frame_queue().size() == 0;
}

bool LinkWriter::ensure_open() {
  if (port_.is_open()) return true;
  const auto now = Clock::now();
  if (now < next_open_attempt_) return false;
  next_open_attempt_ = now + std::chrono::milliseconds(config_.reconnect_interval_ms);
  if (!port_.open().is_ok()) return false;
  connected_.store(true);
  needs_delimiter_ = true;
  pace_time_ = Clock::now();
  pace_tokens_ = 0.0;
  return true;
}

void LinkWriter::discard_frames_while_down() {
  while (const QueuedPacket* packet = streamer_.frame_queue().front()) {
    streamer_.counters().frames_dropped.fetch_add(packet->frames);
    streamer_.frame_queue().pop();
  }
}

void LinkWriter::pace(std::size_t bytes) {
  if (!config_.pace_to_baud) return;
  const double bytes_per_s = port_.baud() / 10.0;
  for (;;) {
    const auto now = Clock::now();
    pace_tokens_ = std::min(
        kMaxBurstBytes,
        pace_tokens_ + bytes_per_s * std::chrono::duration<double>(now - pace_time_).count());
    pace_time_ = now;
    if (pace_tokens_ >= static_cast<double>(bytes)) break;
    std::this_thread::sleep_for(
        std::chrono::duration<double>((static_cast<double>(bytes) - pace_tokens_) / bytes_per_s));
  }
  pace_tokens_ -= static_cast<double>(bytes);
}

void LinkWriter::account_bytes(std::size_t bytes) {
  streamer_.counters().bytes_sent.fetch_add(bytes);
  rate_window_bytes_ += bytes;
  const auto now = Clock::now();
  const double window_s = std::chrono::duration<double>(now - rate_window_start_).count();
  if (window_s >= 1.0) {
    streamer_.counters().link_bytes_per_s.store(
        static_cast<std::uint32_t>(static_cast<double>(rate_window_bytes_) / window_s));
    rate_window_bytes_ = 0;
    rate_window_start_ = now;
  }
}

bool LinkWriter::write_frame(std::span<const std::uint8_t> wire) {
  std::size_t done = 0;
  while (done < wire.size()) {
    const std::size_t chunk = std::min(kWriteChunkBytes, wire.size() - done);
    pace(chunk);
    const auto written = port_.write_some(wire.subspan(done, chunk));
    if (!written.is_ok()) return false;
    if (written.value() == 0) {
      // A device that never drains (nobody reading a pty) must not hold stop() forever.
      if (draining_.load() && Clock::now() >= drain_deadline_) return false;
      if (!port_.wait_writable(20).is_ok()) return false;
      continue;
    }
    done += written.value();
    account_bytes(written.value());
  }
  return true;
}

void LinkWriter::note_port_lost() {
  connected_.store(false);
  streamer_.counters().link_disconnects.fetch_add(1);
}

void LinkWriter::run() {
  std::array<std::uint8_t, kMaxWireFrameBytes> wire;
  while (true) {
    const bool draining = draining_.load();
    if (draining && Clock::now() >= drain_deadline_) break;
    if (!ensure_open()) {
      discard_frames_while_down();
      if (draining) break;
      std::this_thread::sleep_for(kIdleSleep);
      continue;
    }
    if (needs_delimiter_) {
      // Each connection opens with a delimiter: whatever the reader had of a
      // cut-off frame ends here, and the first frame decodes.
      const std::array<std::uint8_t, 1> delimiter{kFrameDelimiter};
      if (write_frame(delimiter)) {
        needs_delimiter_ = false;
      } else if (!port_.is_open()) {
        note_port_lost();
      }
      continue;
    }
    auto& control = streamer_.control_queue();
    auto& frames = streamer_.frame_queue();
    const QueuedPacket* first_control = control.front();
    const bool is_control =
        first_control != nullptr && !(first_control->after_frames && frames.front() != nullptr);
    const QueuedPacket* packet = is_control ? first_control : frames.front();
    if (packet == nullptr) {
      if (draining) break;
      std::this_thread::sleep_for(kIdleSleep);
      continue;
    }
    const auto length = write_link_frame(sequence_, packet->bytes(), wire);
    bool delivered = false;
    if (length) {
      ++sequence_;
      delivered = write_frame(std::span(wire.data(), *length));
    }
    if (is_control) {
      if (delivered)
        streamer_.counters().control_packets_sent.fetch_add(1);
      else
        streamer_.counters().control_packets_dropped.fetch_add(1);
      control.pop();
    } else {
      (delivered ? streamer_.counters().frames_sent : streamer_.counters().frames_dropped)
          .fetch_add(packet->frames);
      frames.pop();
    }
    if (!delivered && !port_.is_open()) note_port_lost();
  }
}

}  // namespace stridecam::protocol
