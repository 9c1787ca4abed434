// Gait events and strides through both sinks, with exact expectations: the
// recorder's events.csv (the contract's format), strides.csv and summary.json,
// the summary rebuilt from strides.csv after a crash, and the link messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "app/device/link_session_sink.hpp"
#include "app/device/session_recorder.hpp"
#include "app/protocol/link_writer.hpp"
#include "app/protocol/stream_decoder.hpp"
#include "drivers/serial/fake_serial_port.hpp"
#include "drivers/storage/session_store.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam::device {
namespace {

using stridecam::testing::read_file;

// Sensor time starts at 7 s, the camera's numbering at 500: the sinks make both
// session-relative.
constexpr double kT0 = 7.0;
constexpr std::uint64_t kFirstFrame = 500;

FrameResult first_frame() {
  FrameResult r;
  r.sequence = kFirstFrame;
  r.timestamp_ns = 7'000'000'000;
  return r;
}

GaitEvent event(Side side, GaitEventType type, double t) {
  return {side, type, kT0 + t, static_cast<double>(kFirstFrame) + t * 120.0};
}

Stride stride(Side side, double strike, double stride_s, double contact, double flight) {
  Stride s;
  s.side = side;
  s.strike_s = kT0 + strike;
  s.stride_time_s = stride_s;
  s.contact_time_s = contact;
  s.flight_time_s = flight;
  s.step_time_s = contact + flight;
  s.next_strike_s = s.strike_s + stride_s;
  return s;
}

TEST(GaitRecords, TheRecorderWritesTheContractsEventsAndTheStrideSummary) {
  SessionStore store(stridecam::testing::fresh_test_dir("gait_records"));
  ASSERT_TRUE(store.prepare().is_ok());
  SessionRecorder recorder(store, {});
  recorder.on_session_start({1, 640, 480, 120.0});
  recorder.on_frame(first_frame());
  recorder.on_gait_event(event(kRight, GaitEventType::kFootStrike, 1.2345678));
  recorder.on_gait_event(event(kLeft, GaitEventType::kToeOff, 1.5));
  recorder.on_stride(stride(kRight, 1.0, 0.7, 0.25, 0.1));
  recorder.on_stride(stride(kLeft, 1.35, 0.8, 0.3, 0.1));
  SessionSummary summary;
  summary.belt_roll_deg = -4.256;
  recorder.on_session_end(summary);
  const std::string dir = recorder.last_session_dir();
  ASSERT_FALSE(dir.empty()) << recorder.last_error().message();
  EXPECT_EQ(read_file(dir + "/events.csv"),
            "side,event,frame,time_s\n"
            "r,foot_strike,148,1.234568\n"
            "l,toe_off,180,1.500000\n");
  EXPECT_EQ(read_file(dir + "/strides.csv"),
            "side,foot_strike_s,stride_time_s,contact_time_s,flight_time_s,step_time_s,"
            "duty_factor\n"
            "r,1.000000,0.700000,0.250000,0.100000,0.350000,0.357143\n"
            "l,1.350000,0.800000,0.300000,0.100000,0.400000,0.375000\n");
  const std::string json = read_file(dir + "/summary.json");
  EXPECT_NE(json.find("\"belt_roll_deg\": -4.26,"), std::string::npos) << json;
  // Both sides: mean stride 0.75 s -> 1.3333 Hz, 160 steps/min, duty 0.275 / 0.75.
  EXPECT_NE(json.find("\"strides\": 2, \"stride_frequency_hz\": 1.3333, \"cadence_spm\": 160.00, "
                      "\"stride_time_s\": 0.7500, \"contact_time_s\": 0.2750, \"flight_time_s\": "
                      "0.1000, \"duty_factor\": 0.3667"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"r\": {\"strides\": 1, \"stride_frequency_hz\": 1.4286"), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"fps\": 120.000"), std::string::npos) << json;
  EXPECT_TRUE(std::filesystem::exists(dir + "/device_events.csv"));
}

TEST(GaitRecords, ACrashKeepsTheFlushedStridesInTheRecoveredSummary) {
  const std::string root = stridecam::testing::fresh_test_dir("gait_records_recovery");
  SessionStore store(root);
  ASSERT_TRUE(store.prepare().is_ok());
  {
    RecorderSettings settings;
    settings.flush_period_ns = 100'000'000;
    SessionRecorder recorder(store, settings);
    recorder.on_session_start({1, 640, 480, 120.0});
    recorder.on_frame(first_frame());
    recorder.on_stride(stride(kRight, 1.0, 0.7, 0.25, 0.1));
    recorder.on_stride(stride(kRight, 1.7, 0.7, 0.25, 0.1));
    FrameResult later = first_frame();
    later.sequence += 60;
    later.timestamp_ns += 500'000'000;  // past the flush period: rows reach the disk
    recorder.on_frame(later);
    // ... and the process dies here: no on_session_end.
  }
  auto recovered = store.recover_interrupted(recovered_session_summary);
  ASSERT_TRUE(recovered.is_ok());
  ASSERT_EQ(recovered->size(), 1u);
  const std::string json = read_file(recovered.value()[0].dir + "/summary.json");
  EXPECT_NE(json.find("\"recovered\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"strides\": 2, \"stride_frequency_hz\": 1.4286"), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"l\": {\"strides\": 0, \"stride_frequency_hz\": null"), std::string::npos)
      << json;
}

TEST(GaitRecords, APowerCutThatTookTheHeadersNewlineRecoversHeaderOnlyFiles) {
  const std::string root = stridecam::testing::fresh_test_dir("gait_records_header_cut");
  SessionStore store(root);
  ASSERT_TRUE(store.prepare().is_ok());
  {
    SessionRecorder recorder(store, RecorderSettings{});
    recorder.on_session_start({1, 640, 480, 120.0});  // headers written and flushed
  }
  const std::string partial = root + "/session-000001.partial";
  ASSERT_TRUE(std::filesystem::is_directory(partial));
  std::map<std::string, std::string> headers;
  for (const auto& f : std::filesystem::directory_iterator(partial)) {
    if (f.path().extension() != ".csv") continue;
    const std::string text = read_file(f.path().string());
    ASSERT_FALSE(text.empty());
    ASSERT_EQ(text.back(), '\n');
    headers[f.path().filename().string()] = text;
    std::filesystem::resize_file(f.path(), text.size() - 1);  // the '\n' never reached the disk
  }
  ASSERT_EQ(headers.count("angles.csv"), 1u);
  auto recovered = store.recover_interrupted(recovered_session_summary);
  ASSERT_TRUE(recovered.is_ok()) << recovered.status().message();
  ASSERT_EQ(recovered->size(), 1u);
  const std::string dir = recovered.value()[0].dir;
  for (const auto& [name, header] : headers)
    EXPECT_EQ(read_file(dir + "/" + name), header) << name << ": the header, whole, and no rows";
  EXPECT_NE(read_file(dir + "/summary.json").find("\"frames_recorded\": 0"), std::string::npos);
}

TEST(GaitRecords, TheLinkCarriesEventsStridesAndTheirSummary) {
  auto streamer = std::make_unique<protocol::LinkStreamer>();
  protocol::LinkSessionSink sink(*streamer, {.baud = 115200});
  drivers::FakeSerialPort port(115200, 1 << 20, 1 << 20);
  protocol::LinkWriter writer(*streamer, port, {.pace_to_baud = false});
  sink.on_session_start({1, 640, 480, 120.0});
  ASSERT_TRUE(writer.start().is_ok());
  sink.on_frame(first_frame());
  sink.on_gait_event(event(kLeft, GaitEventType::kToeOff, 1.25));
  sink.on_stride(stride(kRight, 1.0, 0.7, 0.25, 0.1));
  sink.on_stride(stride(kLeft, 1.35, 0.8, 0.3, 0.1));
  sink.on_session_end({});
  ASSERT_TRUE(writer.stop(2000));

  std::vector<stridecam_link_GaitEvent> events;
  std::vector<stridecam_link_StrideParameters> strides;
  stridecam_link_SessionSummary summary = stridecam_link_SessionSummary_init_zero;
  protocol::StreamDecoder decoder;
  decoder.feed(port.written(), [&](const stridecam_link_Packet& p, std::uint32_t) {
    if (p.which_body == stridecam_link_Packet_gait_event_tag) events.push_back(p.body.gait_event);
    if (p.which_body == stridecam_link_Packet_stride_tag) strides.push_back(p.body.stride);
    if (p.which_body == stridecam_link_Packet_summary_tag) summary = p.body.summary;
  });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].side, stridecam_link_Side_SIDE_LEFT);
  EXPECT_EQ(events[0].kind, stridecam_link_GaitEvent_Kind_KIND_TOE_OFF);
  EXPECT_EQ(events[0].frame, 150u);
  EXPECT_EQ(events[0].time_us, 1'250'000u);
  ASSERT_EQ(strides.size(), 2u);
  EXPECT_EQ(strides[0].stride_index, 0u);
  EXPECT_EQ(strides[1].stride_index, 1u);
  EXPECT_EQ(strides[0].side, stridecam_link_Side_SIDE_RIGHT);
  EXPECT_EQ(strides[0].start_time_us, 1'000'000u);
  EXPECT_EQ(strides[0].duration_us, 700'000u);
  EXPECT_EQ(strides[0].contact_time_us, 250'000u);
  EXPECT_EQ(strides[0].flight_time_us, 100'000u);
  EXPECT_EQ(strides[0].cadence_centi_spm, 17'143u);
  EXPECT_EQ(strides[0].duty_factor_permille, 357u);
  EXPECT_EQ(strides[0].stride_length_mm, 0u) << "no belt speed on the device: unknown";
  EXPECT_EQ(summary.both.strides, 2u);
  EXPECT_EQ(summary.both.stride_frequency_mhz, 1333u);
  EXPECT_EQ(summary.both.cadence_centi_spm, 16'000u);
  EXPECT_EQ(summary.right.strides, 1u);
  EXPECT_EQ(summary.right.contact_time_us, 250'000u);
  EXPECT_EQ(summary.left.duty_factor_permille, 375u);
}

}  // namespace
}  // namespace stridecam::device
