#include "app/device/link_session_sink.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "app/protocol/link_writer.hpp"
#include "app/protocol/stream_decoder.hpp"
#include "drivers/serial/fake_serial_port.hpp"

namespace stridecam::protocol {
namespace {

TEST(FrameSampleFrom, PutsTheSegmentsInContractOrderThenTheFit) {
  SegmentAngles a;
  a.trunk_deg = 1;
  a.pelvis_deg = 2;
  a.thigh_deg[kRight] = 3;
  a.thigh_deg[kLeft] = 4;
  a.shank_deg[kRight] = 5;
  a.shank_deg[kLeft] = 6;
  a.foot_deg[kRight] = 7;
  a.foot_deg[kLeft] = 8;
  const FrameSample s = frame_sample_from(a, 9, 10, true, 0.75F);
  for (std::size_t i = 0; i < kSegmentCount; ++i)
    EXPECT_EQ(s.segment_deg[i], static_cast<float>(i + 1));
  EXPECT_EQ(s.fit, 0.75F);
  EXPECT_EQ(s.frame, 9U);
  EXPECT_EQ(s.sensor_time_us, 10U);
}

// The session start's device_id as a phone decodes it.
std::string device_id_received(const char* device_id) {
  auto streamer = std::make_unique<LinkStreamer>();
  LinkSessionSink sink(*streamer, {.baud = 115200, .device_id = device_id});
  drivers::FakeSerialPort port(115200, 1 << 20, 1 << 20);
  LinkWriter writer(*streamer, port, {.pace_to_baud = false});
  sink.on_session_start({.session_number = 1, .width = 640, .height = 480, .fps = 120.0});
  EXPECT_TRUE(writer.start().is_ok());
  EXPECT_TRUE(writer.stop(2000));
  std::string id = "(no session start)";
  StreamDecoder decoder;
  decoder.feed(port.written(), [&](const stridecam_link_Packet& p, std::uint32_t) {
    if (p.which_body == stridecam_link_Packet_session_start_tag)
      id = p.body.session_start.device_id;
  });
  return id;
}

TEST(LinkSessionSink, SendsA24ByteDeviceIdWholeAndCutsLongerOnesBetweenCharacters) {
  EXPECT_EQ(device_id_received("treadmill-lab-3-camera-A"), "treadmill-lab-3-camera-A");
  // 22 ASCII bytes and two 2-byte characters: the second does not fit.
  EXPECT_EQ(device_id_received("laufband-links-kamera-\xc3\xa4\xc3\xb6"),
            "laufband-links-kamera-\xc3\xa4");
}

TEST(LinkSessionSink, StreamsAPipelineSessionFromFrameZero) {
  auto streamer = std::make_unique<LinkStreamer>();
  LinkSessionSink sink(*streamer, {.baud = 115200, .device_id = "rig"});
  drivers::FakeSerialPort port(115200, 1 << 20, 1 << 20);
  LinkWriter writer(*streamer, port, {.pace_to_baud = false});

  sink.on_session_start({.session_number = 3, .width = 640, .height = 480, .fps = 120.0});
  ASSERT_TRUE(writer.start().is_ok());
  for (std::uint64_t i = 0; i < 20; ++i) {
    device::FrameResult r;
    r.sequence = 500 + i;  // the camera's numbering runs on across sessions
    r.timestamp_ns = 7'000'000'000 + static_cast<std::int64_t>(i) * 8'333'333;
    r.valid = i >= 5;
    r.angles.thigh_deg[kLeft] = -12.5F;
    sink.on_frame(r);
  }
  device::SessionSummary end;
  end.counters.frames_dropped_full = 2;
  sink.on_session_end(end);
  ASSERT_TRUE(writer.stop(2000));

  std::vector<stridecam_link_FrameAngles> frames;
  stridecam_link_SessionStart start = stridecam_link_SessionStart_init_zero;
  stridecam_link_SessionSummary summary = stridecam_link_SessionSummary_init_zero;
  StreamDecoder decoder;
  decoder.feed(port.written(), [&](const stridecam_link_Packet& p, std::uint32_t) {
    if (p.which_body == stridecam_link_Packet_frame_tag) frames.push_back(p.body.frame);
    if (p.which_body == stridecam_link_Packet_session_start_tag) start = p.body.session_start;
    if (p.which_body == stridecam_link_Packet_summary_tag) summary = p.body.summary;
  });
  EXPECT_STREQ(start.device_id, "rig");
  EXPECT_EQ(start.session_id, 3U);
  EXPECT_EQ(start.fps_milli, 120000U);
  EXPECT_EQ(start.processing_width_px, 640U);
  ASSERT_EQ(frames.size(), 20U);
  EXPECT_EQ(frames[0].frame, 0U);
  EXPECT_EQ(frames[0].sensor_time_us, 0U);
  EXPECT_EQ(frames[19].frame, 19U);
  EXPECT_EQ(frames[19].sensor_time_us, 158'333U);
  EXPECT_FALSE(frames[4].valid);
  ASSERT_TRUE(frames[5].valid);
  EXPECT_EQ(frames[5].segment_cdeg[3], -1250);
  EXPECT_EQ(summary.frames, 20U);
  EXPECT_EQ(summary.valid_frames, 15U);
  EXPECT_EQ(summary.link.pipeline_frames_dropped, 2U);
  EXPECT_EQ(summary.link.frames_captured, 20U);
}

}  // namespace
}  // namespace stridecam::protocol
