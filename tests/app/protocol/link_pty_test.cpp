// The link end to end through a real pty pair: the device side is the
// termios driver on the pty's slave, paced to the baud rate by the
// LinkWriter; the phone side reads the master and decodes. A 10 s, 120 fps
// session with the real RBDS001 gait events and strides.
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <thread>

#include "app/protocol/link_streamer.hpp"
#include "app/protocol/link_writer.hpp"
#include "app/protocol/stream_decoder.hpp"
#include "drivers/serial/termios_serial_port.hpp"
#include "tests/app/protocol/gait_session.hpp"

namespace stridecam::protocol {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFps = 120.0;
constexpr double kSessionSeconds = 10.0;

struct PhoneSide {
  std::set<std::uint32_t> frames;
  std::uint32_t events = 0;
  std::uint32_t strides = 0;
  std::uint32_t summaries = 0;
  stridecam_link_LinkStatus final_link = stridecam_link_LinkStatus_init_zero;
  std::uint64_t bytes = 0;
  Clock::time_point first_byte{};
  Clock::time_point last_byte{};
  DecoderCounters counters;
};

// Reads the pty master until `stop` and 300 ms of silence.
void read_phone_side(int master_fd, std::atomic<bool>& stop, PhoneSide& phone) {
  StreamDecoder decoder;
  std::uint8_t chunk[4096];
  auto last_activity = Clock::now();
  while (!(stop.load() && Clock::now() - last_activity > std::chrono::milliseconds(300))) {
    pollfd entry{master_fd, POLLIN, 0};
    if (::poll(&entry, 1, 20) <= 0) continue;
    const ssize_t n = ::read(master_fd, chunk, sizeof chunk);
    if (n <= 0) continue;
    const auto now = Clock::now();
    if (phone.bytes == 0) phone.first_byte = now;
    phone.last_byte = last_activity = now;
    phone.bytes += static_cast<std::uint64_t>(n);
    decoder.feed(std::span(chunk, static_cast<std::size_t>(n)), [&](const stridecam_link_Packet& p,
                                                                    std::uint32_t) {
      switch (p.which_body) {
        case stridecam_link_Packet_frame_tag:
          phone.frames.insert(p.body.frame.frame);
          break;
        case stridecam_link_Packet_frame_batch_tag:
          for (std::uint32_t i = 0; i < p.body.frame_batch.entry_count; ++i) {
            phone.frames.insert(p.body.frame_batch.first_frame + i * p.body.frame_batch.frame_step);
          }
          break;
        case stridecam_link_Packet_gait_event_tag:
          ++phone.events;
          break;
        case stridecam_link_Packet_stride_tag:
          ++phone.strides;
          break;
        case stridecam_link_Packet_summary_tag:
          ++phone.summaries;
          phone.final_link = p.body.summary.link;
          break;
        default:
          break;
      }
    });
  }
  phone.counters = decoder.counters();
}

struct SessionResult {
  LinkPlan plan;
  PhoneSide phone;
  stridecam_link_LinkStatus device = stridecam_link_LinkStatus_init_zero;
  std::uint32_t frames_posted = 0;
  std::uint32_t events_posted = 0;
  std::uint32_t strides_posted = 0;
  double max_post_ms = 0.0;
  double posting_s = 0.0;  // wall time of the whole posting loop
  double bytes_per_s = 0.0;
};

SessionResult stream_session(std::uint32_t baud) {
  SessionResult result;
  auto session = testing::GaitSession::load(STRIDECAM_SHARED_DIR "/data/fukuchi-rbds001", kFps);
  if (!session.is_ok()) {
    std::printf("skipped: %s\n", session.status().message().data());
    std::exit(77);
  }
  int master = -1, slave = -1;
  char slave_path[128] = {};
  if (::openpty(&master, &slave, slave_path, nullptr, nullptr) != 0) {
    std::printf("skipped: no pty available\n");
    std::exit(77);
  }
  std::atomic<bool> stop_reader{false};
  std::thread reader([&] { read_phone_side(master, stop_reader, result.phone); });

  auto streamer = std::make_unique<LinkStreamer>();
  streamer->configure({.baud = baud, .fps = kFps});
  result.plan = streamer->plan();
  drivers::TermiosSerialPort port(slave_path, baud);
  LinkWriter writer(*streamer, port);
  EXPECT_TRUE(writer.start().is_ok());

  stridecam_link_SessionStart start = stridecam_link_SessionStart_init_zero;
  start.fps_milli = 120000;
  streamer->post_session_start(start);
  const auto& controls = session->controls();
  std::size_t next_control = 0;
  const auto frames = static_cast<std::uint32_t>(kSessionSeconds * kFps);
  const auto t0 = Clock::now();
  for (std::uint32_t f = 0; f < frames; ++f) {
    const double t = f / kFps;
    std::this_thread::sleep_until(
        t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t)));
    const auto before = Clock::now();
    for (; next_control < controls.size() && controls[next_control].time_s <= t; ++next_control) {
      const stridecam_link_Packet& c = controls[next_control].packet;
      if (c.which_body == stridecam_link_Packet_gait_event_tag) {
        streamer->post_gait_event(c.body.gait_event);
        ++result.events_posted;
      } else {
        streamer->post_stride(c.body.stride);
        ++result.strides_posted;
      }
    }
    streamer->post_frame(session->frame(f));
    ++result.frames_posted;
    result.max_post_ms =
        std::max(result.max_post_ms,
                 std::chrono::duration<double, std::milli>(Clock::now() - before).count());
  }
  result.posting_s = std::chrono::duration<double>(Clock::now() - t0).count();
  streamer->post_summary(stridecam_link_SessionSummary_init_zero,
                         static_cast<std::uint64_t>(kSessionSeconds * 1e6));
  EXPECT_TRUE(writer.stop(20'000)) << "the link drains after the session";
  result.device = streamer->counters().snapshot(0);
  stop_reader.store(true);
  reader.join();
  ::close(slave);
  ::close(master);
  const double seconds =
      std::chrono::duration<double>(result.phone.last_byte - result.phone.first_byte).count();
  result.bytes_per_s = seconds > 0 ? static_cast<double>(result.phone.bytes) / seconds : 0.0;
  std::printf(
      "baud %u: plan mode %d decimation %u batch %u; %u frames posted, phone got %zu "
      "frames, %u events, %u strides; device: sent %u decimated %u dropped %u pending %u; "
      "%llu bytes at %.0f B/s = %.1f%% of %u B/s; longest post %.3f ms\n",
      baud, result.plan.mode, result.plan.decimation, result.plan.frames_per_batch,
      result.frames_posted, result.phone.frames.size(), result.phone.events, result.phone.strides,
      result.device.frames_sent, result.device.frames_decimated, result.device.frames_dropped,
      result.device.frames_pending, static_cast<unsigned long long>(result.phone.bytes),
      result.bytes_per_s, 100.0 * result.bytes_per_s / (baud / 10.0), baud / 10,
      result.max_post_ms);
  return result;
}

void expect_every_frame_accounted(const SessionResult& r) {
  EXPECT_EQ(r.device.frames_captured, r.frames_posted);
  EXPECT_EQ(r.device.frames_pending, 0U);
  EXPECT_EQ(r.device.frames_sent + r.device.frames_decimated + r.device.frames_dropped,
            r.frames_posted);
  EXPECT_EQ(r.phone.frames.size(), r.device.frames_sent) << "every frame sent arrives";
  EXPECT_EQ(r.phone.events, r.events_posted);
  EXPECT_EQ(r.phone.strides, r.strides_posted);
  EXPECT_EQ(r.device.control_packets_dropped, 0U);
  EXPECT_EQ(r.phone.summaries, 1U);
  EXPECT_EQ(r.phone.final_link.frames_captured, r.frames_posted);
  EXPECT_EQ(r.phone.counters.resyncs, 0U);
  EXPECT_EQ(r.phone.counters.packets_missed, 0U);
  // The pipeline never waits on the link: a post that waited for the wire
  // would take ~490 ms at 9600 baud (one full batch). The bounds are loose on
  // purpose: a loaded CI machine, qemu or sanitizers must not fail them.
  EXPECT_LT(r.max_post_ms, 250.0);
  EXPECT_LT(r.posting_s, kSessionSeconds + 2.0) << "the camera's pace, whatever the link";
}

TEST(LinkOverPty, At115200BaudEveryFrameAndEventArrivesWithin60PercentOfCapacity) {
  const SessionResult r = stream_session(115200);
  EXPECT_EQ(r.plan.mode, stridecam_link_FrameMode_FRAME_MODE_FULL_RATE);
  expect_every_frame_accounted(r);
  EXPECT_EQ(r.phone.frames.size(), r.frames_posted);
  EXPECT_EQ(r.device.frames_dropped, 0U);
  EXPECT_GT(r.strides_posted, 20U);
  EXPECT_LE(r.bytes_per_s, 0.60 * 11520);
}

TEST(LinkOverPty, At9600BaudTheStreamDecimatesAndCountsEveryFrame) {
  const SessionResult r = stream_session(9600);
  EXPECT_EQ(r.plan.mode, stridecam_link_FrameMode_FRAME_MODE_DECIMATED);
  expect_every_frame_accounted(r);
  EXPECT_GT(r.device.frames_decimated, r.frames_posted / 2);
  EXPECT_EQ(r.device.frames_dropped, 0U) << "the plan fits: degrade by design, not by loss";
  // Every decimation-th frame, from the first.
  EXPECT_EQ(r.phone.frames.size(), (r.frames_posted + r.plan.decimation - 1) / r.plan.decimation);
  EXPECT_EQ(*r.phone.frames.rbegin() % r.plan.decimation, 0U);
  EXPECT_LE(r.bytes_per_s, 960 * 1.02) << "paced to the line rate";
}

// The USB-serial adapter unplugged and replugged mid-session: the port's
// name (a symlink, like /dev/serial/by-id/...) vanishes, then comes back on a
// new device. Frames meanwhile are dropped and counted, the pipeline never
// waits, and the phone side decodes from the first frame after the replug.
TEST(LinkOverPty, SurvivesTheAdapterBeingUnpluggedAndReplugged) {
  const std::string link = std::string(STRIDECAM_TEST_TMP_DIR) + "/ttyUSB-link-test";
  std::filesystem::create_directories(STRIDECAM_TEST_TMP_DIR);
  std::filesystem::remove(link);
  int master1 = -1, slave1 = -1, master2 = -1, slave2 = -1;
  char path1[128] = {}, path2[128] = {};
  ASSERT_EQ(::openpty(&master1, &slave1, path1, nullptr, nullptr), 0);
  ::close(slave1);  // only the driver holds the device side open
  std::filesystem::create_symlink(path1, link);

  auto streamer = std::make_unique<LinkStreamer>();
  streamer->configure({.baud = 115200, .fps = kFps});
  drivers::TermiosSerialPort port(link.c_str(), 115200);
  LinkWriter writer(*streamer, port, {.reconnect_interval_ms = 20});
  ASSERT_TRUE(writer.start().is_ok());
  std::atomic<bool> stop1{false};
  PhoneSide before;
  std::thread reader1([&] { read_phone_side(master1, stop1, before); });

  std::uint32_t frame = 0;
  double max_post_ms = 0.0;
  auto post_for = [&](double seconds) {
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(seconds));
    while (Clock::now() < until) {
      FrameSample s;
      s.frame = frame;
      s.sensor_time_us = static_cast<std::uint64_t>(frame * 1e6 / kFps);
      const auto t = Clock::now();
      streamer->post_frame(s);
      max_post_ms = std::max(max_post_ms,
                             std::chrono::duration<double, std::milli>(Clock::now() - t).count());
      ++frame;
      std::this_thread::sleep_for(std::chrono::microseconds(8333));
    }
  };
  post_for(0.5);
  stop1.store(true);
  reader1.join();
  ::close(master1);  // unplugged
  std::filesystem::remove(link);
  post_for(0.5);
  EXPECT_FALSE(writer.connected());

  ASSERT_EQ(::openpty(&master2, &slave2, path2, nullptr, nullptr), 0);
  std::filesystem::create_symlink(path2, link);  // replugged
  std::atomic<bool> stop2{false};
  PhoneSide after;
  std::thread reader2([&] { read_phone_side(master2, stop2, after); });
  post_for(0.8);
  streamer->post_summary(stridecam_link_SessionSummary_init_zero, 0);
  EXPECT_TRUE(writer.stop(5000));
  stop2.store(true);
  reader2.join();
  ::close(slave2);
  ::close(master2);
  std::filesystem::remove(link);

  const stridecam_link_LinkStatus c = streamer->counters().snapshot(0);
  std::printf(
      "unplug/replug: %u frames, %zu before + %zu after on the phone, %u dropped, %u "
      "disconnects; longest post %.3f ms\n",
      c.frames_captured, before.frames.size(), after.frames.size(), c.frames_dropped,
      c.link_disconnects, max_post_ms);
  EXPECT_EQ(c.link_disconnects, 1U);
  EXPECT_GT(before.frames.size(), 30U);
  EXPECT_GT(after.frames.size(), 40U);
  EXPECT_GT(c.frames_dropped, 30U) << "frames while unplugged are dropped, not queued";
  EXPECT_EQ(c.frames_sent + c.frames_dropped + c.frames_decimated, c.frames_captured);
  EXPECT_EQ(before.frames.size() + after.frames.size(), c.frames_sent);
  EXPECT_EQ(after.summaries, 1U);
  EXPECT_EQ(after.counters.crc_errors + after.counters.malformed_frames, 0U)
      << "the new device's stream starts clean";
  EXPECT_LT(max_post_ms, 250.0);
}

}  // namespace
}  // namespace stridecam::protocol
