// Device mode end to end with the real frame processor: a camera replaying a
// generator clip (RBDS001's real running, rendered) at real-time pace, a fake
// button on the real clock, the phone link through a pty pair. Press, learn,
// track, press: the stream the phone decodes and the session on storage must
// both hold the clip's strides (count and frequency against the generator's
// truth). Then 1200 frames of live tracking must allocate nothing.
//
// Under qemu the clip is replayed at a quarter of real time (sensor time is
// the clip's whatever the pace; what the emulator still cannot keep up with
// is dropped and counted, as on a slow board).
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>
#include <vector>

#include "app/device/link_session_sink.hpp"
#include "app/device/session_pipeline.hpp"
#include "app/device/session_recorder.hpp"
#include "app/device/tracking_processor.hpp"
#include "app/protocol/link_writer.hpp"
#include "app/protocol/stream_decoder.hpp"
#include "drivers/serial/termios_serial_port.hpp"
#include "drivers/storage/session_store.hpp"
#include "tests/app/device/clip_camera.hpp"
#include "tests/app/device/pipeline_rig.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/run_command.hpp"
#include "tests/synth/generator.hpp"

namespace stridecam::device {
namespace {

using namespace stridecam::device::testing;
using Clock = std::chrono::steady_clock;
constexpr std::int64_t kMs = 1'000'000;

#if defined(STRIDECAM_SANITIZER_BUILD) || defined(STRIDECAM_UNDER_EMULATOR)
constexpr double kPace = 0.25;  // the clip at 15 fps: ASan at -O1 tracks ~100 frames/s
#else
constexpr double kPace = 1.0;
#endif
// The generator's "quick" scenario (320x240, 60 fps, 2 s of empty treadmill)
// made 12 s long: 10 s of running, 26 complete strides (13 of each foot).
constexpr double kClipSeconds = 12.0;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);)
    lines.push_back(line);
  return lines;
}

// A number after "key": in a JSON text (the first one).
double json_number(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? NAN : std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

struct Clip {
  Status status;
  std::filesystem::path dir;
  int empty_frames = 0;
  double truth_strides = 0;
  double truth_frequency_hz = 0;
  std::vector<std::string> truth_events;  // events.csv rows
};

const Clip& clip() {
  static const Clip* c = [] {
    auto* out = new Clip;
    auto options = synth::scenario_by_name("quick");
    if (!options) {
      out->status = options.status();
      return out;
    }
    options->seconds = kClipSeconds;
    options->format = synth::VideoFormat::kY4m;
    options->write_masks = false;
    out->dir = stridecam::testing::fresh_test_dir("device_tracking_clip");
    out->empty_frames = static_cast<int>(std::lround(options->empty_s * options->fps));
    out->status = synth::generate_clip(options.value(), out->dir);
    if (!out->status) return out;
    const std::string summary = stridecam::testing::read_file(out->dir / "summary.json");
    // The generator's top-level "strides" counts gait cycles (the fewer of the
    // two sides); the device, like `analyze`, counts every stride of either foot.
    out->truth_strides = json_number(summary.substr(summary.find("\"r\": {")), "strides") +
                         json_number(summary.substr(summary.find("\"l\": {")), "strides");
    out->truth_frequency_hz = json_number(summary, "stride_frequency_hz");
    out->truth_events = lines_of(stridecam::testing::read_file(out->dir / "events.csv"));
    return out;
  }();
  return *c;
}

// What the phone decodes from the pty's master side.
struct Phone {
  std::atomic<bool> stop{false};
  std::uint32_t frames = 0, valid_frames = 0, gait_events = 0, strides = 0, summaries = 0;
  std::vector<double> stride_durations_s;
  stridecam_link_SessionSummary summary = stridecam_link_SessionSummary_init_zero;
  protocol::DecoderCounters counters;
};

void read_phone(int master_fd, Phone& phone) {
  protocol::StreamDecoder decoder;
  std::uint8_t chunk[4096];
  auto last_byte = Clock::now();
  while (!(phone.stop.load() && Clock::now() - last_byte > std::chrono::milliseconds(300))) {
    pollfd entry{master_fd, POLLIN, 0};
    if (::poll(&entry, 1, 20) <= 0) continue;
    const ssize_t n = ::read(master_fd, chunk, sizeof chunk);
    if (n <= 0) continue;
    last_byte = Clock::now();
    decoder.feed(
        std::span(chunk, static_cast<std::size_t>(n)),
        [&](const stridecam_link_Packet& p, std::uint32_t) {
          if (p.which_body == stridecam_link_Packet_frame_tag) {
            ++phone.frames;
            phone.valid_frames += p.body.frame.valid ? 1 : 0;
          } else if (p.which_body == stridecam_link_Packet_frame_batch_tag) {
            phone.frames += p.body.frame_batch.entry_count;
          } else if (p.which_body == stridecam_link_Packet_gait_event_tag) {
            ++phone.gait_events;
          } else if (p.which_body == stridecam_link_Packet_stride_tag) {
            ++phone.strides;
            phone.stride_durations_s.push_back(p.body.stride.duration_us * 1e-6);
          } else if (p.which_body == stridecam_link_Packet_summary_tag) {
            ++phone.summaries;
            phone.summary = p.body.summary;
          }
        },
        [](protocol::DecodeEvent, std::uint64_t) {});
  }
  phone.counters = decoder.counters();
}

PipelineSettings pipeline_settings_for(const VideoInfo& video) {
  return testing::pipeline_settings_for(video.width, video.height, video.fps);
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v)
    sum += x;
  return v.empty() ? NAN : sum / static_cast<double>(v.size());
}

TEST(DeviceTracking, PressLearnTrackPressStreamsAndStoresTheStrides) {
  const auto t0 = Clock::now();
  ASSERT_TRUE(clip().status.is_ok()) << clip().status.message();
  ClipCamera camera({(clip().dir / "video.y4m").string(), kPace, -1});
  ASSERT_TRUE(camera.status().is_ok()) << camera.status().message();
  const VideoInfo& video = camera.info();

  int master = -1, slave = -1;
  char slave_path[128] = {};
  if (::openpty(&master, &slave, slave_path, nullptr, nullptr) != 0) GTEST_SKIP() << "no pty";
  Phone phone;
  std::thread reader([&] { read_phone(master, phone); });
  auto streamer = std::make_unique<protocol::LinkStreamer>();
  protocol::LinkSessionSink link(*streamer, {.baud = 115200});
  drivers::TermiosSerialPort port(slave_path, 115200);
  protocol::LinkWriter writer(*streamer, port);
  ASSERT_TRUE(writer.start().is_ok());

  SessionStore store(stridecam::testing::fresh_test_dir("device_tracking_sessions"));
  ASSERT_TRUE(store.prepare().is_ok());
  SessionRecorder recorder(store, {});
  TrackingProcessor processor({.fps = video.fps});
  const PipelineSettings settings = pipeline_settings_for(video);
  SessionPipeline pipeline(camera, processor, link, recorder, settings);
  ASSERT_TRUE(pipeline.configure().is_ok());

  ControllerRig rig(pipeline);
  DeviceController& controller = rig.controller;
  ASSERT_TRUE(controller.start().is_ok());
  auto step_until = [&](auto done) {
    return wait_for(
        [&] {
          EXPECT_TRUE(controller.step().is_ok());
          return done();
        },
        240'000);
  };
  rig.press_after(50 * kMs);
  ASSERT_TRUE(step_until([&] { return controller.state() == DeviceState::kTracking; }));
  // The runner is on the belt, then leaves with the clip's end; the coach presses.
  ASSERT_TRUE(step_until([&] { return camera.clip_done(); }));
  rig.press_after(10 * kMs);
  ASSERT_TRUE(step_until([&] { return controller.sessions_finished() == 1; }));
  const SessionSummary summary = controller.last_summary();
  EXPECT_EQ(summary.end, SessionEnd::kButton);
  EXPECT_TRUE(writer.stop(20'000)) << "the link drains";
  phone.stop = true;
  reader.join();
  ::close(slave);
  ::close(master);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  // The phone's view.
  const double truth_strides = clip().truth_strides;
  const double truth_hz = clip().truth_frequency_hz;
  const double phone_hz = 1.0 / mean(phone.stride_durations_s);
  const PipelineCounters& c = summary.counters;
  std::printf(
      "device e2e (pace %.2f): %llu frames captured, %llu processed (%llu dropped), %llu valid; "
      "phone: %u frames, %u gait events, %u strides at %.4f Hz; truth: %.0f strides at %.4f Hz; "
      "%.1f s\n",
      kPace, static_cast<unsigned long long>(c.frames_captured),
      static_cast<unsigned long long>(c.frames_processed),
      static_cast<unsigned long long>(c.frames_dropped_full),
      static_cast<unsigned long long>(c.valid_frames), phone.frames, phone.gait_events,
      phone.strides, phone_hz, truth_strides, truth_hz, seconds);
  EXPECT_EQ(phone.counters.crc_errors, 0u);
  EXPECT_EQ(phone.summaries, 1u);
  EXPECT_GT(c.valid_frames, c.frames_processed / 2);
  // Strides are lost to the tracker deciding sides (frames before are
  // invalid) and the gait detector's 1 s warm-up: about three (23 of 26
  // measured). The bound allows one short left/right swap episode on top
  // (seen on this clip before the near shoe was segmented on the belt): it
  // costs four, as the strides around it have two strikes of one foot and
  // are dropped, never reported wrong. An invented stride would exceed the
  // truth.
  EXPECT_GE(phone.strides, truth_strides - 7);
  EXPECT_LE(phone.strides, truth_strides + 1);
  EXPECT_NEAR(phone_hz / truth_hz, 1.0, 0.05);
  EXPECT_GE(phone.gait_events, 2 * phone.strides);
  EXPECT_EQ(phone.summary.both.strides, phone.strides);
  EXPECT_NEAR(phone.summary.both.stride_frequency_mhz * 1e-3, phone_hz, 0.002);

  // The stored session says the same.
  const auto sessions = store.committed_sessions();
  ASSERT_EQ(sessions.size(), 1u) << recorder.last_error().message();
  const std::filesystem::path dir = sessions[0];
  const auto events = lines_of(stridecam::testing::read_file(dir / "events.csv"));
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0], "side,event,frame,time_s");
  EXPECT_EQ(events.size() - 1, phone.gait_events);
  const auto strides = lines_of(stridecam::testing::read_file(dir / "strides.csv"));
  EXPECT_EQ(strides.size() - 1, phone.strides);
  const std::string json = stridecam::testing::read_file(dir / "summary.json");
  EXPECT_EQ(json_number(json, "strides"), phone.strides) << json;
  EXPECT_NEAR(json_number(json, "stride_frequency_hz"), phone_hz, 1e-3) << json;
  EXPECT_NE(stridecam::testing::read_file(dir / "device_events.csv").find("model_ready"),
            std::string::npos);
  EXPECT_NE(stridecam::testing::read_file(dir / "model.txt").find("stridecam-body-model 1"),
            std::string::npos);

  // Every stored strike lies near a truth strike of the same side.
  int matched = 0, strikes = 0;
  for (std::size_t i = 1; i < events.size(); ++i) {
    if (events[i].find("foot_strike") == std::string::npos) continue;
    ++strikes;
    const double t = std::strtod(events[i].c_str() + events[i].rfind(',') + 1, nullptr);
    for (std::size_t j = 1; j < clip().truth_events.size(); ++j) {
      const std::string& truth = clip().truth_events[j];
      if (truth[0] != events[i][0] || truth.find("foot_strike") == std::string::npos) continue;
      // Session time starts at the first processed frame, after the settle frames.
      const double truth_t = std::strtod(truth.c_str() + truth.rfind(',') + 1, nullptr) -
                             settings.exposure_settle_frames / video.fps;
      if (std::abs(truth_t - t) < 0.05) ++matched;
    }
  }
  std::printf("stored strikes: %d, %d within 50 ms of a truth strike of the same side\n", strikes,
              matched);
  // The tracker's feet are not the truth's (README: accuracy): most, not all.
  EXPECT_GE(matched, 0.7 * strikes);
}

TEST(DeviceTracking, LiveTrackingAllocatesNothingOver1200Frames) {
#if defined(STRIDECAM_SANITIZER_BUILD)
  // ASan owns malloc (the guard counts operator new only): the host and
  // arm64 builds measure this.
  GTEST_SKIP() << "allocation counting is measured by the non-sanitizer builds";
#endif
  ASSERT_TRUE(clip().status.is_ok()) << clip().status.message();
  // The running part of the clip over and over: a tracker that loses the
  // runner at each jump and finds it again must not allocate either.
  ClipCamera camera({(clip().dir / "video.y4m").string(), 2 * kPace, clip().empty_frames});
  ASSERT_TRUE(camera.status().is_ok());
  const VideoInfo& video = camera.info();
  TrackingProcessor processor({.fps = video.fps});
  CountingSink link;
  SessionStore store(stridecam::testing::fresh_test_dir("device_tracking_allocations"));
  ASSERT_TRUE(store.prepare().is_ok());
  SessionRecorder recorder(store, {});
  ObservedSink storage(recorder);
  SessionPipeline pipeline(camera, processor, link, storage, pipeline_settings_for(video));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  // Into steady state: tracking with decided sides and the first strides out,
  // and the recorder past its one-off work (files opened, model written).
  ASSERT_TRUE(
      wait_for([&] { return link.strides.load() >= 2 && storage.models.load() == 1; }, 240'000));
  std::uint64_t allocations = 0, frames = 0, valid = 0;
  const int strides_before = link.strides.load();
  {
    stridecam::testing::AllocationGuard guard;
    const PipelineCounters from = pipeline.counters();
    while (pipeline.progress().frames_processed < from.frames_processed + 1200)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    allocations = guard.allocations();
    const PipelineCounters to = pipeline.counters();
    frames = to.frames_processed - from.frames_processed;
    valid = to.valid_frames - from.valid_frames;
  }
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kButton);
  std::printf(
      "allocation guard (real processor): %llu allocations over %llu frames (%llu valid, %d "
      "strides; malloc counted: %s)\n",
      static_cast<unsigned long long>(allocations), static_cast<unsigned long long>(frames),
      static_cast<unsigned long long>(valid), link.strides.load() - strides_before,
      stridecam::testing::AllocationGuard::counts_malloc() ? "yes" : "no, ASan");
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(frames, 1200u);
  EXPECT_GT(valid, frames / 2);
  EXPECT_GT(link.strides.load(), strides_before) << "strides kept coming during the guard";
  EXPECT_EQ(summary.counters.frames_captured, summary.counters.frames_settling +
                                                  summary.counters.frames_dropped_full +
                                                  summary.counters.frames_processed);
}

}  // namespace
}  // namespace stridecam::device
