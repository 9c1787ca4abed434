// 30 minutes of device operation at accelerated pace: 216 000 frames of
// sensor time at 120 fps, fed as fast as the generated camera can make them
// (so also with back-pressure drops). Memory must stay flat: RSS is reported
// after the warm-up and at the end, and (outside ASan) not one allocation is
// made in between.
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "tests/app/device/pipeline_rig.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam::device {
namespace {

using namespace stridecam::device::testing;
using stridecam::testing::fresh_test_dir;

long rss_kib() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

TEST(DeviceSoak, ThirtyMinutesOfFramesKeepMemoryFlat) {
  constexpr std::uint64_t kFrames = 30 * 60 * 120;
  GeneratedCameraSettings cam_settings;
  cam_settings.fps = 120;
  // STRIDECAM_SOAK_SPEEDUP=N paces the camera at N times real time (16: the
  // 30 minutes take 112 s); unset, frames come as fast as they can be made.
  if (const char* speedup = std::getenv("STRIDECAM_SOAK_SPEEDUP")) {
    cam_settings.real_time = true;
    cam_settings.speedup = std::atof(speedup);
  }
  cam_settings.fail_after_frames = static_cast<std::int64_t>(kFrames);  // then "unplugged"
  GeneratedCamera camera(cam_settings);
  ForegroundCountProcessor processor(quick_processor());
  CountingSink link;
  SessionStore store(fresh_test_dir("device_soak"));
  ASSERT_TRUE(store.prepare().is_ok());
  SessionRecorder recorder(store, {});
  SessionPipeline pipeline(camera, processor, link, recorder, pipeline_settings_for(cam_settings));
  ASSERT_TRUE(pipeline.configure().is_ok());
  ASSERT_TRUE(pipeline.start_session().is_ok());
  ASSERT_TRUE(wait_for([&] { return pipeline.progress().frames_captured >= 5000; }));
  const long rss_start = rss_kib();
  std::uint64_t allocations = 0;
  {
    stridecam::testing::AllocationGuard guard;
    while (!pipeline.progress().camera_lost)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    allocations = guard.allocations();
  }
  const long rss_end = rss_kib();
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kCameraLost);
  const PipelineCounters& c = summary.counters;
  std::printf(
      "soak: %llu frames captured (%.1f min of sensor time at 120 fps), %llu processed, %llu "
      "dropped (pipeline full), %llu link drops, %llu storage drops; RSS %ld KiB after warm-up, "
      "%ld KiB at the end (%+ld KiB); %llu allocations (malloc counted: %s)\n",
      static_cast<unsigned long long>(c.frames_captured),
      static_cast<double>(c.frames_captured) / 120.0 / 60.0,
      static_cast<unsigned long long>(c.frames_processed),
      static_cast<unsigned long long>(c.frames_dropped_full),
      static_cast<unsigned long long>(c.link_frames_dropped),
      static_cast<unsigned long long>(c.storage_frames_dropped), rss_start, rss_end,
      rss_end - rss_start, static_cast<unsigned long long>(allocations),
      stridecam::testing::AllocationGuard::counts_malloc() ? "yes" : "no, ASan");
  EXPECT_EQ(c.frames_captured, kFrames);
  EXPECT_EQ(c.frames_captured, c.frames_settling + c.frames_dropped_full + c.frames_processed);
#if defined(STRIDECAM_UNDER_EMULATOR)
  // qemu-user's RSS is the emulator's: its code cache grows as it translates
  // paths the warm-up did not take. The allocation count is the exact check.
  constexpr long kMaxGrowthKib = 4096;
#else
  constexpr long kMaxGrowthKib = 1024;
#endif
  EXPECT_LT(rss_end - rss_start, kMaxGrowthKib) << "memory grew";
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(recorder.frames_recorded() + c.storage_frames_dropped, c.frames_processed);
}

}  // namespace
}  // namespace stridecam::device
