// The device pipeline with its real threads, queues and recorder, on a
// generated camera: allocation-free steady state, conservation of frames, and
// the faults (wedged or failing link, full disk, lost camera).
#include "app/device/session_pipeline.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "drivers/camera/video_file_device_camera.hpp"
#include "tests/app/device/pipeline_rig.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam::device {
namespace {

using namespace stridecam::device::testing;
using stridecam::testing::fresh_test_dir;

std::uint64_t lines_of(const std::string& text) {
  std::uint64_t n = 0;
  for (char c : text)
    n += c == '\n';
  return n;
}

void expect_frames_conserved(const SessionSummary& s) {
  const PipelineCounters& c = s.counters;
  EXPECT_EQ(c.frames_captured, c.frames_settling + c.frames_dropped_full + c.frames_processed);
}

TEST(SessionPipeline, SteadyStateAllocatesNothingOver1200Frames) {
  GeneratedCameraSettings cam_settings;
  cam_settings.width = 320;
  cam_settings.height = 240;
  cam_settings.fps = 600;
  cam_settings.real_time = true;
  cam_settings.chroma = true;  // the slots copy Cb/Cr too, still without allocating
  GeneratedCamera camera(cam_settings);
  ForegroundCountProcessor processor(quick_processor());
  CountingSink link;
  SessionStore store(fresh_test_dir("pipeline_allocations"));
  ASSERT_TRUE(store.prepare().is_ok());
  SessionRecorder recorder(store, {});
  ObservedSink storage(recorder);
  SessionPipeline pipeline(camera, processor, link, storage, pipeline_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().frames_processed >= 200; }));
  ASSERT_EQ(pipeline.progress().phase, ProcessingPhase::kTracking);
  // The recorder opens its files and writes the model once per session, on
  // its own thread: on a loaded machine that can lag the processing thread,
  // so the steady state starts once it has done so.
  ASSERT_TRUE(wait_for([&] { return storage.models.load() == 1 && storage.frames.load() >= 200; }));
  std::uint64_t allocations = 0, frames = 0;
  {
    stridecam::testing::AllocationGuard guard;
    const std::uint64_t from = pipeline.progress().frames_processed;
    while (pipeline.progress().frames_processed < from + 1200)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    allocations = guard.allocations();
    frames = pipeline.progress().frames_processed - from;
  }
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kButton);
  std::printf("allocation guard: %llu allocations over %llu frames (malloc counted: %s)\n",
              static_cast<unsigned long long>(allocations), static_cast<unsigned long long>(frames),
              stridecam::testing::AllocationGuard::counts_malloc() ? "yes" : "no, ASan");
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(frames, 1200u);
  expect_frames_conserved(summary);
  EXPECT_EQ(recorder.frames_recorded() + summary.counters.storage_frames_dropped,
            summary.counters.frames_processed);
  EXPECT_FALSE(recorder.last_session_dir().empty()) << recorder.last_error().message();
  const std::string angles =
      stridecam::testing::read_file(recorder.last_session_dir() + "/angles.csv");
  EXPECT_EQ(lines_of(angles), recorder.frames_recorded() + 1);
  EXPECT_EQ(angles.substr(0, 20), "frame,time_s,valid,t");
  EXPECT_NE(stridecam::testing::read_file(recorder.last_session_dir() + "/device_events.csv")
                .find("model_ready"),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(recorder.last_session_dir() + "/model.txt"));
  EXPECT_EQ(camera.exposure_locks(), 1);
}

TEST(SessionPipeline, WedgedLinkDropsItsFramesButNothingElseWaits) {
  GeneratedCameraSettings cam_settings;
  cam_settings.fps = 1000;
  cam_settings.real_time = true;
  GeneratedCamera camera(cam_settings);
  ForegroundCountProcessor processor(quick_processor());
  BlockingSink link;
  CountingSink storage;
  SessionPipeline pipeline(camera, processor, link, storage, pipeline_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().frames_processed >= 1000; }));
  EXPECT_EQ(pipeline.progress().phase, ProcessingPhase::kTracking);
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kButton);
  ASSERT_TRUE(wait_for([&] { return storage.ends.load() == 1; }));
  EXPECT_EQ(link.frames.load(), 1u) << "the link took one frame and never returned";
  EXPECT_GE(summary.counters.link_frames_dropped,
            summary.counters.frames_processed - SinkWorker::kFrameLimit - 1);
  EXPECT_EQ(storage.frames.load() + summary.counters.storage_frames_dropped,
            summary.counters.frames_processed);
  expect_frames_conserved(summary);
  link.release();  // lets the worker drain before the pipeline is destroyed
}

TEST(SessionPipeline, FailingSerialWritesLeaveThePipelineAlone) {
  GeneratedCameraSettings cam_settings;
  cam_settings.fps = 1000;
  cam_settings.real_time = true;
  GeneratedCamera camera(cam_settings);
  ForegroundCountProcessor processor(quick_processor());
  drivers::FakeSerialPort port(115200, 1 << 16, 64);
  ASSERT_TRUE(port.open().is_ok());
  port.unplug();  // every write fails from now on
  SerialRecordSink link(port);
  CountingSink storage;
  SessionPipeline pipeline(camera, processor, link, storage, pipeline_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().frames_processed >= 600; }));
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kButton);
  ASSERT_TRUE(wait_for([&] { return link.ends.load() == 1 && storage.ends.load() == 1; }));
  EXPECT_EQ(link.write_failures.load(), link.frames.load());
  EXPECT_EQ(link.frames.load() + summary.counters.link_frames_dropped,
            summary.counters.frames_processed);
  EXPECT_EQ(storage.frames.load() + summary.counters.storage_frames_dropped,
            summary.counters.frames_processed);
  EXPECT_TRUE(storage.event_seen[static_cast<int>(DeviceEventKind::kModelReady)].load());
}

TEST(SessionPipeline, FullDiskStopsRecordingNotTracking) {
  GeneratedCameraSettings cam_settings;
  cam_settings.fps = 1000;
  cam_settings.real_time = true;
  GeneratedCamera camera(cam_settings);
  ForegroundCountProcessor processor(quick_processor());
  CountingSink link;
  SessionStore store(fresh_test_dir("pipeline_disk_full"));
  ASSERT_TRUE(store.prepare().is_ok());
  LimitedDisk disk(20'000);
  RecorderSettings recorder_settings;
  recorder_settings.buffer_bytes = 4096;
  recorder_settings.flush_period_ns = 50'000'000;
  SessionRecorder recorder(store, recorder_settings, std::make_unique<LimitedAppendFile>(disk),
                           std::make_unique<LimitedAppendFile>(disk));
  SessionPipeline pipeline(camera, processor, link, recorder, pipeline_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().storage_gave_up; }));
  const std::uint64_t at_full = pipeline.progress().frames_processed;
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().frames_processed >= at_full + 500; }))
      << "tracking goes on after the disk filled";
  EXPECT_EQ(pipeline.progress().phase, ProcessingPhase::kTracking);
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kButton);
  EXPECT_TRUE(summary.storage_full);
  ASSERT_TRUE(wait_for([&] { return link.ends.load() == 1; }));
  EXPECT_TRUE(link.event_seen[static_cast<int>(DeviceEventKind::kStorageFull)].load())
      << "the phone is told";
  EXPECT_EQ(recorder.last_error().code(), StatusCode::kResourceExhausted);
  ASSERT_FALSE(recorder.last_session_dir().empty()) << "the summary still commits the folder";
  const std::string angles =
      stridecam::testing::read_file(recorder.last_session_dir() + "/angles.csv");
  ASSERT_FALSE(angles.empty());
  EXPECT_EQ(angles.back(), '\n') << "the file ends on a whole row";
  EXPECT_EQ(lines_of(angles), recorder.frames_recorded() + 1);
  EXPECT_LT(recorder.frames_recorded(), summary.counters.frames_processed);
  EXPECT_NE(stridecam::testing::read_file(recorder.last_session_dir() + "/summary.json")
                .find("\"storage_full\": true"),
            std::string::npos);
  EXPECT_EQ(disk.free_bytes(), 0u);
}

// Slower than a file can be read: a camera would lose frames behind it.
class SlowProcessor final : public FrameProcessor {
 public:
  Status configure(int width, int height) override { return inner_.configure(width, height); }
  void begin_session() override { inner_.begin_session(); }
  void process(const Frame& frame, FrameResult& result) override {
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    inner_.process(frame, result);
  }
  std::size_t describe_model(std::span<char> out) const override {
    return inner_.describe_model(out);
  }

 private:
  ForegroundCountProcessor inner_{quick_processor()};
};

// `stridecam replay`: a recorded video is a finite camera that must not lose
// a frame, and whose end is the end of the session, not a lost camera.
TEST(SessionPipeline, AFiniteSourceWaitsForProcessingAndEndsCleanly) {
  GeneratedCameraSettings cam_settings;
  GeneratedCamera generated(cam_settings);
  constexpr std::uint64_t kFrames = 300;
  VideoFileDeviceCamera camera(std::make_unique<GeneratedClip>(generated, kFrames), false);
  SlowProcessor processor;
  CountingSink link, storage;
  SessionPipeline pipeline(camera, processor, link, storage, replay_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().source_ended; }));
  EXPECT_FALSE(pipeline.progress().camera_lost);
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kShutdown);
  ASSERT_TRUE(pipeline.wait_sinks_finished(10'000));
  EXPECT_EQ(summary.counters.frames_captured, kFrames);
  EXPECT_EQ(summary.counters.frames_processed, kFrames);
  EXPECT_EQ(summary.counters.frames_dropped_full, 0u);
  EXPECT_EQ(link.frames.load(), kFrames);
  EXPECT_EQ(link.last_sequence.load(), kFrames - 1);
  EXPECT_EQ(link.ends.load(), 1);
  EXPECT_FALSE(link.event_seen[static_cast<int>(DeviceEventKind::kCameraLost)])
      << "the video's end is not a lost camera";
  expect_frames_conserved(summary);
}

// What the processing thread is handed: each frame's own Cb/Cr, at 4:2:0
// size, copied into the slot (packed rows, not the camera's padded ones).
class ChromaCheckingProcessor final : public FrameProcessor {
 public:
  Status configure(int width, int height) override {
    chroma_width_ = (width + 1) / 2;
    chroma_height_ = (height + 1) / 2;
    return inner_.configure(width, height);
  }
  void begin_session() override { inner_.begin_session(); }
  void process(const Frame& frame, FrameResult& result) override {
    if (holds_its_chroma(frame)) ++frames_with_their_chroma;
    inner_.process(frame, result);
  }
  std::size_t describe_model(std::span<char> out) const override {
    return inner_.describe_model(out);
  }

  std::atomic<std::uint64_t> frames_with_their_chroma{0};

 private:
  bool holds_its_chroma(const Frame& frame) const {
    if (!frame.yuv().has_chroma()) return false;
    for (const ConstGrayView plane : {frame.u, frame.v}) {
      if (!plane.same_size(chroma_width_, chroma_height_) || plane.stride != plane.width)
        return false;
    }
    for (int y = 0; y < chroma_height_; ++y) {
      for (int x = 0; x < chroma_width_; ++x) {
        if (frame.u.at(x, y) != generated_cb(frame.sequence) ||
            frame.v.at(x, y) != generated_cr(frame.sequence))
          return false;
      }
    }
    return true;
  }

  ForegroundCountProcessor inner_{quick_processor()};
  int chroma_width_ = 0, chroma_height_ = 0;
};

TEST(SessionPipeline, EveryFrameReachesTheProcessorWithItsOwnChroma) {
  GeneratedCameraSettings cam_settings;
  cam_settings.width = 161;  // odd: chroma 81x61
  cam_settings.height = 121;
  cam_settings.chroma = true;
  GeneratedCamera generated(cam_settings);
  constexpr std::uint64_t kFrames = 300;
  VideoFileDeviceCamera camera(std::make_unique<GeneratedClip>(generated, kFrames), false);
  ChromaCheckingProcessor processor;
  CountingSink link, storage;
  SessionPipeline pipeline(camera, processor, link, storage, replay_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().source_ended; }));
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kShutdown);
  EXPECT_EQ(summary.counters.frames_processed, kFrames);
  EXPECT_EQ(processor.frames_with_their_chroma.load(), kFrames);
}

// A camera whose chroma is not 4:2:0 of its luma is a configuration error,
// said once, like a wrong frame size.
class WrongChromaCamera final : public DeviceCamera, public FrameSource {
 public:
  Status start() override { return Status::ok(); }
  void stop() override {}
  FrameSource& frames() override { return *this; }
  Status lock_exposure() override { return Status::ok(); }
  std::uint64_t dropped_frames() const override { return 0; }
  const VideoInfo& info() const override { return info_; }
  Status next(Frame& frame) override {
    frame.luma = {pixels_.data(), 64, 48, 64};
    frame.u = frame.v = {pixels_.data(), 64, 48, 64};  // full size, not half
    frame.sequence = sequence_++;
    return Status::ok();
  }

 private:
  VideoInfo info_{64, 48, 30.0, -1};
  std::vector<std::uint8_t> pixels_ = std::vector<std::uint8_t>(64 * 48, 100);
  std::uint64_t sequence_ = 0;
};

TEST(SessionPipeline, ChromaOfTheWrongSizeFailsTheSession) {
  WrongChromaCamera camera;
  ForegroundCountProcessor processor(quick_processor());
  CountingSink link, storage;
  PipelineSettings settings = pipeline_settings_for(64, 48, 30.0);
  settings.exposure_settle_frames = 0;
  SessionPipeline pipeline(camera, processor, link, storage, settings);
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().failed; }));
  EXPECT_NE(pipeline.failure().message().find("chroma planes"), std::string_view::npos)
      << pipeline.failure().message();
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kShutdown);
  EXPECT_EQ(summary.counters.frames_processed, 0u);
}

}  // namespace
}  // namespace stridecam::device
