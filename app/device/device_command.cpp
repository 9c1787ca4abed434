#include "app/device/device_command.hpp"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "app/cli/exit_codes.hpp"
#include "app/cli/option_parser.hpp"
#include "app/device/device_config.hpp"
#include "app/device/device_controller.hpp"
#include "app/device/link_session_sink.hpp"
#include "app/device/session_pipeline.hpp"
#include "app/device/session_recorder.hpp"
#include "app/device/tracking_processor.hpp"
#include "app/protocol/link_writer.hpp"
#include "board/board_devices.hpp"
#include "board/board_profile.hpp"
#include "board/rpi4/board_constants.hpp"
#include "board/systemd/service_notifier.hpp"
#include "drivers/storage/session_store.hpp"

namespace stridecam::device {
namespace {

using cli::kExitFailure;
using cli::kExitOk;
using cli::kExitUsage;

std::atomic<bool> g_quit{false};

void request_quit(int) {
  g_quit.store(true);
}

void say(std::string_view message) {
  std::fprintf(stderr, "stridecam run: %.*s\n", static_cast<int>(message.size()), message.data());
}

// The configuration: --config FILE, else the installed file if there is one,
// else the built-in defaults; board defaults filled in.
Result<DeviceConfig> configuration(int argc, char** argv) {
  constexpr const char* kUsage = "usage: stridecam run [--config FILE]";
  auto parsed = cli::parse_options(argc, argv, {{"config", true}});
  if (!parsed) {
    return Status::error(StatusCode::kInvalidArgument, "%.*s; %s",
                         static_cast<int>(parsed.status().message().size()),
                         parsed.status().message().data(), kUsage);
  }
  if (!parsed->positional.empty()) {
    return Status::error(StatusCode::kInvalidArgument, "unexpected argument '%s' (%s)",
                         parsed->positional[0].c_str(), kUsage);
  }
  std::string path = parsed->get("config").value_or("");
  std::error_code ec;
  if (path.empty() && std::filesystem::exists(kDefaultConfigPath, ec)) path = kDefaultConfigPath;
  Result<DeviceConfig> config =
      path.empty() ? Result<DeviceConfig>(DeviceConfig{}) : load_device_config(path);
  if (!config) return config;
  const board::BoardProfile* profile =
      config->board == "auto" ? board::detect_board() : board::find_board(config->board);
  // Not a known Pi (a development machine): the Pi 4's pin map, so the
  // messages below name real devices.
  apply_board_defaults(config.value(), profile != nullptr ? *profile : board::rpi4::kProfile);
  return config;
}

// The board's devices as its configuration names them.
board::BoardDeviceSettings board_device_settings(const DeviceConfig& c) {
  board::BoardDeviceSettings s;
  s.board = c.board;
  s.camera.width = c.camera_width;
  s.camera.height = c.camera_height;
  s.camera.fps = c.camera_fps;
  s.button = {c.gpio_chip, static_cast<unsigned>(c.button_line), c.button_active_low};
  s.led = {c.gpio_chip, static_cast<unsigned>(c.led_line), c.led_active_low};
  s.serial_device = c.serial_device;
  s.serial_baud = static_cast<std::uint32_t>(c.serial_baud);
  return s;
}

// Sessions are recorded if the store can be prepared; sessions a power cut
// interrupted are recovered first.
bool prepare_store(SessionStore& store) {
  if (Status s = store.prepare(); !s) {
    say(s.message());
    say("sessions will not be recorded");
    return false;
  }
  if (auto recovered = store.recover_interrupted(recovered_session_summary); !recovered) {
    say(recovered.status().message());
  } else {
    for (const RecoveredSession& r : recovered.value())
      std::fprintf(stderr, "stridecam run: recovered interrupted session %s (%llu rows kept)\n",
                   r.dir.c_str(), static_cast<unsigned long long>(r.csv_rows));
  }
  return true;
}

// The stream the camera actually configured (the ISP may align the size).
PipelineSettings pipeline_settings_for(const DeviceConfig& c, const VideoInfo& stream) {
  PipelineSettings p;
  p.width = stream.width > 0 ? stream.width : c.camera_width;
  p.height = stream.height > 0 ? stream.height : c.camera_height;
  p.fps = stream.fps > 0 ? stream.fps : c.camera_fps;
  p.exposure_settle_frames = c.exposure_settle_frames;
  return p;
}

// The button and LED loop until SIGTERM/SIGINT, then the link drained.
int run_controller(const DeviceConfig& c, board::BoardDevices& hw, SessionPipeline& pipeline,
                   protocol::LinkWriter& writer) {
  SteadyClock clock;
  SdNotifier notifier = SdNotifier::from_environment();
  ControllerSettings controller_settings;
  controller_settings.debounce.debounce_ns = static_cast<std::int64_t>(c.debounce_ms) * 1'000'000;
  controller_settings.debounce.long_press_ns =
      static_cast<std::int64_t>(c.long_press_ms) * 1'000'000;
  controller_settings.camera_stall_ns = static_cast<std::int64_t>(c.camera_stall_ms) * 1'000'000;
  DeviceController controller(clock, *hw.button, *hw.led, pipeline, notifier, controller_settings);
  std::signal(SIGTERM, request_quit);
  std::signal(SIGINT, request_quit);
  if (Status s = controller.start(); !s) {
    say(s.message());
    return kExitFailure;
  }
  say("ready: press the button to start a session");
  const Status end = controller.run(g_quit);
  writer.stop(/*drain_timeout_ms=*/500);
  if (!end) {
    say(end.message());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

int run_device_command(int argc, char** argv) {
  auto config = configuration(argc, argv);
  if (!config) {
    say(config.status().message());
    return config.status().code() == StatusCode::kInvalidArgument ? kExitUsage : kExitFailure;
  }
  const DeviceConfig& c = config.value();
  board::BoardDevices hw;
  if (!board::open_board_devices(board_device_settings(c), hw, say)) return kExitFailure;

  SessionStore store(c.session_dir);
  const bool recording = prepare_store(store);
  RecorderSettings recorder_settings;
  recorder_settings.flush_period_ns = static_cast<std::int64_t>(c.flush_period_ms) * 1'000'000;
  recorder_settings.config_text = format_device_config(c);
  SessionRecorder recorder(store, recorder_settings);
  NullSessionSink no_recording;

  // The phone link: the pipeline posts packets to the streamer, the writer's
  // thread drains them into the port, so the camera never waits on the link.
  auto streamer = std::make_unique<protocol::LinkStreamer>();  // ~45 KB, once
  protocol::LinkSessionSink link(*streamer, {.baud = static_cast<std::uint32_t>(c.serial_baud)});
  protocol::LinkWriter writer(*streamer, *hw.serial);
  if (Status s = writer.start(); !s) {
    say(s.message());
    return kExitFailure;
  }

  const PipelineSettings pipeline_settings = pipeline_settings_for(c, hw.camera->frames().info());
  TrackingProcessorSettings processor_settings;
  processor_settings.fps = pipeline_settings.fps;
  processor_settings.background_frames = c.background_frames;
  TrackingProcessor processor(processor_settings);  // sized by pipeline.configure()
  SessionPipeline pipeline(*hw.camera, processor, link,
                           recording ? static_cast<SessionSink&>(recorder) : no_recording,
                           pipeline_settings);
  if (Status s = pipeline.configure(); !s) {
    say(s.message());
    return kExitFailure;
  }
  return run_controller(c, hw, pipeline, writer);
}

}  // namespace stridecam::device
