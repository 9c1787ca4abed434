// stridecam replay VIDEO --serial PORT [--baud N] [--fps F] [--as-fast-as-possible]
//                  [--capture FILE]
//
// Runs the device's per-frame path on a recorded video and streams it on a
// serial port exactly as `stridecam run` does with the camera: the same
// TrackingProcessor (frames before the tracker knows the near leg go out
// invalid, as live), the same live gait detector and the same LinkSessionSink
// turning them into session start, frame packets (as the link budget allows),
// gait events, strides, status once a second and the summary. Only the
// threads differ: one loop here, so no frame is ever dropped.
// --capture also writes the exact bytes sent to FILE (or, without --serial,
// only to FILE, paced as the link would be).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "algo/gait/live_gait_detector.hpp"
#include "app/cli/protocol_commands.hpp"
#include "app/device/gait_sample.hpp"
#include "app/device/link_session_sink.hpp"
#include "app/device/tracking_processor.hpp"
#include "app/protocol/link_streamer.hpp"
#include "app/protocol/link_writer.hpp"
#include "drivers/camera/open_video.hpp"
#include "drivers/serial/termios_serial_port.hpp"

namespace stridecam::cli {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;
constexpr int kDrainTimeoutMs = 60'000;

std::atomic<bool> g_interrupted{false};
void on_interrupt(int) {
  g_interrupted.store(true);
}

// Forwards to a real port (if any) and appends every accepted byte to a file.
class CapturingPort final : public drivers::SerialPort {
 public:
  CapturingPort(drivers::SerialPort* inner, std::FILE* capture, std::uint32_t baud)
      : inner_(inner), capture_(capture), baud_(baud) {}
  Status open() override { return inner_ ? inner_->open() : Status::ok(); }
  void close() override {
    if (inner_) inner_->close();
  }
  bool is_open() const override { return inner_ ? inner_->is_open() : true; }
  std::uint32_t baud() const override { return baud_; }
  Result<std::size_t> write_some(std::span<const std::uint8_t> bytes) override {
    Result<std::size_t> written =
        inner_ ? inner_->write_some(bytes) : Result<std::size_t>(bytes.size());
    if (written.is_ok() && capture_ != nullptr)
      std::fwrite(bytes.data(), 1, written.value(), capture_);
    return written;
  }
  Result<std::size_t> read_some(std::span<std::uint8_t> out) override {
    return inner_ ? inner_->read_some(out) : Result<std::size_t>(std::size_t{0});
  }
  Status wait_writable(int timeout_ms) override {
    return inner_ ? inner_->wait_writable(timeout_ms) : Status::ok();
  }
  Status wait_readable(int timeout_ms) override {
    return inner_ ? inner_->wait_readable(timeout_ms) : Status::ok();
  }

 private:
  drivers::SerialPort* inner_;
  std::FILE* capture_;
  std::uint32_t baud_;
};

struct ReplayOptions {
  const char* video = nullptr;
  const char* serial = nullptr;
  const char* capture = nullptr;
  std::uint32_t baud = 115200;
  double fps = 0.0;
  bool realtime = true;
};

bool parse(int argc, char** argv, ReplayOptions& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--serial" && has_value) {
      o.serial = argv[++i];
    } else if (arg == "--capture" && has_value) {
      o.capture = argv[++i];
    } else if (arg == "--baud" && has_value) {
      o.baud = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    } else if (arg == "--fps" && has_value) {
      o.fps = std::strtod(argv[++i], nullptr);
      if (!(o.fps > 0.0 && o.fps <= 1000.0)) {
        std::fprintf(stderr, "stridecam replay: --fps must be in (0, 1000]\n");
        return false;
      }
    } else if (arg == "--as-fast-as-possible") {
      o.realtime = false;
    } else if (arg.size() > 1 && arg[0] == '-') {
      std::fprintf(stderr, "stridecam replay: unknown or incomplete option '%s'\n", argv[i]);
      return false;
    } else if (o.video == nullptr) {
      o.video = argv[i];
    } else {
      std::fprintf(stderr, "stridecam replay: only one video may be given\n");
      return false;
    }
  }
  if (o.video == nullptr || (o.serial == nullptr && o.capture == nullptr)) {
    std::fprintf(stderr,
                 "stridecam replay: needs a VIDEO and --serial PORT\nusage: stridecam replay %s\n",
                 kReplaySynopsis);
    return false;
  }
  if (!drivers::is_supported_baud(o.baud)) {
    std::fprintf(stderr, "stridecam replay: --baud must be a standard rate from 9600 to 921600\n");
    return false;
  }
  return true;
}

void print_status(const char* what, const Status& s) {
  std::fprintf(stderr, "stridecam replay: %s%.*s\n", what, static_cast<int>(s.message().size()),
               s.message().data());
}

const char* mode_text(stridecam_link_FrameMode mode) {
  switch (mode) {
    case stridecam_link_FrameMode_FRAME_MODE_FULL_RATE:
      return "full rate";
    case stridecam_link_FrameMode_FRAME_MODE_BATCHED:
      return "batched";
    case stridecam_link_FrameMode_FRAME_MODE_DECIMATED:
      return "decimated";
    default:
      return "?";
  }
}

}  // namespace

int run_replay_command(int argc, char** argv) {
  ReplayOptions o;
  if (!parse(argc, argv, o)) return kExitUsage;
  auto source = open_video(o.video, o.fps);
  if (!source.is_ok()) {
    print_status("", source.status());
    return kExitFailure;
  }
  FrameSource& video = *source.value();
  const VideoInfo info = video.info();
  if (!(info.fps > 0.0)) {
    std::fprintf(stderr, "stridecam replay: '%s' has no frame rate; give --fps\n", o.video);
    return kExitUsage;
  }

  std::FILE* capture = nullptr;
  if (o.capture != nullptr) {
    capture = std::fopen(o.capture, "wb");
    if (capture == nullptr) {
      std::fprintf(stderr, "stridecam replay: cannot write '%s': %s\n", o.capture,
                   std::strerror(errno));
      return kExitFailure;
    }
  }
  std::unique_ptr<drivers::TermiosSerialPort> serial;
  if (o.serial != nullptr) serial = std::make_unique<drivers::TermiosSerialPort>(o.serial, o.baud);
  CapturingPort port(serial.get(), capture, o.baud);

  auto streamer = std::make_unique<protocol::LinkStreamer>();
  streamer->configure({.baud = o.baud, .fps = info.fps});
  const protocol::LinkPlan& plan = streamer->plan();
  char frames_text[48];
  if (plan.decimation > 1) {
    std::snprintf(frames_text, sizeof frames_text, "every %u. frame", plan.decimation);
  } else {
    std::snprintf(frames_text, sizeof frames_text, "every frame");
  }
  std::fprintf(stderr,
               "stridecam replay: %dx%d at %.3f fps; link %u baud: %s, %s, %u per packet, worst "
               "case %u of %u bytes/s\n",
               info.width, info.height, info.fps, o.baud, mode_text(plan.mode), frames_text,
               plan.frames_per_batch, plan.frame_bytes_per_s + plan.control_reserve_bytes_per_s,
               plan.capacity_bytes_per_s);

  device::TrackingProcessor processor({.fps = info.fps});
  LiveGaitDetector gait;
  if (Status s = processor.configure(info.width, info.height); !s) {
    print_status("", s);
    return kExitFailure;
  }
  if (Status s = gait.configure({.fps = info.fps}); !s) {
    print_status("", s);
    return kExitFailure;
  }
  protocol::LinkSessionSink link(*streamer, {.baud = o.baud, .device_id = "replay"});

  protocol::LinkWriter writer(*streamer, port);
  const Status started = writer.start();
  if (!started.is_ok()) print_status("waiting for the port: ", started);

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  link.on_session_start(
      {static_cast<std::uint32_t>(std::time(nullptr)), info.width, info.height, info.fps});
  std::size_t gait_events = 0, strides = 0;
  auto forward_gait = [&] {
    for (const GaitEvent& e : gait.events())
      link.on_gait_event(e);
    for (const Stride& s : gait.strides())
      link.on_stride(s);
    gait_events += gait.events().size();
    strides += gait.strides().size();
  };

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Frame frame;
  device::FrameResult result;
  device::SessionSummary summary;
  std::int64_t first_ns = -1;
  std::uint64_t last_time_us = 0;
  int status = kExitOk;
  while (!g_interrupted.load()) {
    const Status next = video.next(frame);
    if (next.code() == StatusCode::kEndOfStream) break;
    if (!next.is_ok()) {
      print_status("", next);
      status = kExitFailure;
      break;
    }
    if (first_ns < 0) first_ns = frame.timestamp_ns;
    processor.process(frame, result);
    last_time_us = static_cast<std::uint64_t>((frame.timestamp_ns - first_ns) / 1000);
    if (o.realtime) std::this_thread::sleep_until(t0 + std::chrono::microseconds(last_time_us));
    link.on_frame(result);
    ++summary.counters.frames_captured;
    ++summary.counters.frames_processed;
    summary.counters.valid_frames += result.valid ? 1 : 0;
    gait.push(device::gait_sample_from(result));
    forward_gait();
  }
  gait.finish();
  forward_gait();
  link.on_session_end(summary);
  const bool drained = writer.stop(kDrainTimeoutMs);
  if (capture != nullptr) std::fclose(capture);

  const stridecam_link_LinkStatus s = streamer->counters().snapshot(last_time_us);
  std::fprintf(stderr,
               "stridecam replay: %u frames (%llu tracked), %zu gait events, %zu strides: %u sent, "
               "%u decimated, %u dropped, %u pending; %llu bytes sent, %u link overruns, %u "
               "disconnects%s\n",
               s.frames_captured, static_cast<unsigned long long>(summary.counters.valid_frames),
               gait_events, strides, s.frames_sent, s.frames_decimated, s.frames_dropped,
               s.frames_pending, static_cast<unsigned long long>(s.bytes_sent), s.link_overruns,
               s.link_disconnects, drained ? "" : " (link did not drain in time)");
  return status;
}

}  // namespace stridecam::cli
