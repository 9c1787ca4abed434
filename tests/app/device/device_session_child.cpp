// A device process for the kill -9 test: the real controller, pipeline and
// recorder on a generated real-time camera and a scripted button. Session 1
// is pressed on and off; session 2 starts and runs until the process is
// killed. Prints "session S frame N" to stdout (unbuffered) every 10 frames.
//
//   device_session_child STORE_DIR
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>

#include "tests/app/device/pipeline_rig.hpp"

using namespace stridecam;
using namespace stridecam::device;
using namespace stridecam::device::testing;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  constexpr std::int64_t kMs = 1'000'000;
  GeneratedCameraSettings cam_settings;
  cam_settings.fps = 100;
  cam_settings.real_time = true;
  GeneratedCamera camera(cam_settings);
  camera.on_frame = [](int session, std::uint64_t frame) {
    if (frame % 10 != 0) return;
    char line[64];
    const int n = std::snprintf(line, sizeof line, "session %d frame %llu\n", session,
                                static_cast<unsigned long long>(frame));
    (void)!::write(STDOUT_FILENO, line, static_cast<std::size_t>(n));
  };
  ForegroundCountProcessor processor(quick_processor());
  NullSessionSink link;
  SessionStore store(argv[1]);
  if (!store.prepare()) return 1;
  RecorderSettings recorder_settings;  // flush every 0.5 s, as on the device
  SessionRecorder recorder(store, recorder_settings);
  PipelineSettings pipeline_settings = pipeline_settings_for(cam_settings);
  pipeline_settings.exposure_settle_frames = 0;  // angles.csv frame = camera frame
  SessionPipeline pipeline(camera, processor, link, recorder, pipeline_settings);
  if (!pipeline.configure()) return 1;
  ControllerRig rig(pipeline);
  if (!rig.controller.start()) return 1;
  const std::int64_t t0 = rig.clock.now_ns();
  rig.button.add_press(t0 + 100 * kMs, 100 * kMs);    // session 1
  rig.button.add_press(t0 + 1'500 * kMs, 100 * kMs);  // ends it
  rig.button.add_press(t0 + 2'500 * kMs, 100 * kMs);  // session 2, never stopped
  std::atomic<bool> quit{false};
  return rig.controller.run(quit).is_ok() ? 0 : 1;
}
