#include "app/protocol/link_streamer.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/protocol/link_writer.hpp"
#include "app/protocol/stream_decoder.hpp"
#include "drivers/serial/fake_serial_port.hpp"
#include "tests/support/allocation_guard.hpp"

namespace stridecam::protocol {
namespace {

FrameSample sample(std::uint32_t frame) {
  FrameSample s;
  s.frame = frame;
  s.sensor_time_us = frame * 8333ULL;
  s.valid = frame % 10 != 0;
  for (std::size_t i = 0; i < kSegmentCount; ++i)
    s.segment_deg[i] = -20.0F + 5.0F * static_cast<float>(i) + static_cast<float>(frame) * 0.01F;
  return s;
}

stridecam_link_GaitEvent event(std::uint32_t frame) {
  return {stridecam_link_Side_SIDE_RIGHT, stridecam_link_GaitEvent_Kind_KIND_FOOT_STRIKE, frame,
          frame * 8333ULL};
}

struct Received {
  std::uint32_t frames = 0;
  std::uint32_t events = 0;
  std::uint32_t starts = 0;
  std::uint32_t summaries = 0;
  stridecam_link_LinkStatus final_link = stridecam_link_LinkStatus_init_zero;
};

Received decode(std::span<const std::uint8_t> bytes) {
  Received r;
  StreamDecoder decoder;
  decoder.feed(bytes, [&](const stridecam_link_Packet& p, std::uint32_t) {
    switch (p.which_body) {
      case stridecam_link_Packet_frame_tag:
        ++r.frames;
        break;
      case stridecam_link_Packet_frame_batch_tag:
        r.frames += p.body.frame_batch.entry_count;
        break;
      case stridecam_link_Packet_gait_event_tag:
        ++r.events;
        break;
      case stridecam_link_Packet_session_start_tag:
        ++r.starts;
        break;
      case stridecam_link_Packet_summary_tag:
        ++r.summaries;
        r.final_link = p.body.summary.link;
        break;
      default:
        break;
    }
  });
  EXPECT_EQ(decoder.counters().resyncs, 0U);
  return r;
}

void expect_every_frame_accounted(const LinkCounters& c) {
  EXPECT_EQ(c.frames_captured.load(),
            c.frames_sent.load() + c.frames_decimated.load() + c.frames_dropped.load());
}

TEST(LinkStreamer, AFullFrameQueueDropsFramesButNeverEvents) {
  auto streamer = std::make_unique<LinkStreamer>();
  streamer->configure({.baud = 115200, .fps = 120.0});
  for (std::uint32_t f = 0; f < 100; ++f) {
    streamer->post_frame(sample(f));
    if (f % 10 == 0) streamer->post_gait_event(event(f));
  }
  const LinkCounters& c = streamer->counters();
  EXPECT_EQ(c.frames_captured.load(), 100U);
  EXPECT_EQ(c.frames_dropped.load(), 100U - LinkStreamer::kFrameQueueCapacity);
  EXPECT_EQ(c.link_overruns.load(), 100U - LinkStreamer::kFrameQueueCapacity);
  EXPECT_EQ(streamer->control_queue().size(), 10U);
  EXPECT_EQ(c.control_packets_dropped.load(), 0U);

  drivers::FakeSerialPort port(115200, 1 << 20, 1 << 20);
  LinkWriter writer(*streamer, port, {.pace_to_baud = false});
  ASSERT_TRUE(writer.start().is_ok());
  ASSERT_TRUE(writer.stop(2000));
  const Received r = decode(port.written());
  EXPECT_EQ(r.events, 10U);
  EXPECT_EQ(r.frames, LinkStreamer::kFrameQueueCapacity);
  EXPECT_EQ(c.frames_sent.load(), LinkStreamer::kFrameQueueCapacity);
  expect_every_frame_accounted(c);
}

TEST(LinkStreamer, PostingFramesAllocatesNothingAndEveryFrameIsAccounted) {
  auto streamer = std::make_unique<LinkStreamer>();
  streamer->configure({.baud = 9600, .fps = 120.0});
  drivers::FakeSerialPort port(9600, 1 << 22, 16);
  LinkWriter writer(*streamer, port, {.pace_to_baud = false});
  ASSERT_TRUE(writer.start().is_ok());
  stridecam_link_SessionStart start = stridecam_link_SessionStart_init_zero;
  streamer->post_session_start(start);
  {
    testing::AllocationGuard guard;
    for (std::uint32_t f = 0; f < 2400; ++f) {
      streamer->post_frame(sample(f));
      if (f % 40 == 0) streamer->post_gait_event(event(f));
      if (f % 64 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_EQ(guard.allocations(), 0U);
  }
  streamer->post_summary(stridecam_link_SessionSummary_init_zero, 20'000'000);
  ASSERT_TRUE(writer.stop(5000));
  const LinkCounters& c = streamer->counters();
  expect_every_frame_accounted(c);
  EXPECT_GT(c.frames_decimated.load(), 0U);
  const Received r = decode(port.written());
  EXPECT_EQ(r.starts, 1U);
  EXPECT_EQ(r.events, 60U);
  EXPECT_EQ(r.summaries, 1U);
  EXPECT_EQ(r.frames, c.frames_sent.load());
  EXPECT_EQ(c.bytes_sent.load(), port.written().size() - 0U);
}

TEST(LinkWriter, AnUnpluggedPortDropsFramesKeepsEventsAndResumesOnReplug) {
  auto streamer = std::make_unique<LinkStreamer>();
  streamer->configure({.baud = 115200, .fps = 120.0});
  drivers::FakeSerialPort port(115200, 1 << 20, 1 << 20);
  LinkWriter writer(*streamer, port, {.pace_to_baud = false, .reconnect_interval_ms = 5});
  ASSERT_TRUE(writer.start().is_ok());
  auto wait_drained = [&] {
    for (int i = 0;
         i < 2000 && (streamer->frame_queue().size() + streamer->control_queue().size()) > 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  for (std::uint32_t f = 0; f < 20; ++f)
    streamer->post_frame(sample(f));
  wait_drained();
  port.unplug();
  streamer->post_frame(sample(20));  // the write that finds the port gone
  for (int i = 0; i < 200 && writer.connected(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FALSE(writer.connected());
  for (std::uint32_t f = 21; f < 40; ++f)
    streamer->post_frame(sample(f));
  streamer->post_gait_event(event(39));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(streamer->control_queue().size(), 1U) << "events wait for the link";
  port.replug();
  for (int i = 0; i < 500 && !writer.connected(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(writer.connected());
  for (std::uint32_t f = 40; f < 60; ++f)
    streamer->post_frame(sample(f));
  ASSERT_TRUE(writer.stop(2000));

  const LinkCounters& c = streamer->counters();
  EXPECT_EQ(c.link_disconnects.load(), 1U);
  EXPECT_EQ(port.open_count(), 2U);
  EXPECT_GE(c.frames_dropped.load(), 20U);
  EXPECT_EQ(c.frames_sent.load(), 40U);
  expect_every_frame_accounted(c);
  const Received r = decode(port.written());
  EXPECT_EQ(r.frames, 40U);
  EXPECT_EQ(r.events, 1U);
}

TEST(LinkWriter, StopGivesUpOnAPortThatNeverDrains) {
  auto streamer = std::make_unique<LinkStreamer>();
  streamer->configure({.baud = 115200, .fps = 120.0});
  drivers::FakeSerialPort port(115200, 1 << 16, 0);  // accepts nothing, ever
  LinkWriter writer(*streamer, port, {.pace_to_baud = false});
  ASSERT_TRUE(writer.start().is_ok());
  for (std::uint32_t f = 0; f < 10; ++f)
    streamer->post_frame(sample(f));
  const auto before = std::chrono::steady_clock::now();
  EXPECT_FALSE(writer.stop(100)) << "the queue could not drain";
  EXPECT_LT(std::chrono::steady_clock::now() - before, std::chrono::seconds(2));
}

}  // namespace
}  // namespace stridecam::protocol
