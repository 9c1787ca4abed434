// stridecam replay VIDEO --serial PORT [--baud N] [--fps F] [--as-fast-as-possible]
//                  [--capture FILE]
//
// Runs the device's own SessionPipeline on a recorded video and streams it on
// a serial port exactly as `stridecam run` does with the camera: the video is
// the camera (VideoFileDeviceCamera), behind it the same TrackingProcessor,
// live gait detector and LinkSessionSink turning them into session start,
// frame packets (as the link budget allows), gait events, strides, status
// once a second and the summary. A video is not a camera in two ways only: no
// frame is skipped while exposure settles, and none is dropped when
// processing is behind (the pipeline waits for the file instead).
// --capture also writes the exact bytes sent to FILE (or, without --serial,
// only to FILE, paced as the link would be).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <thread>

#include "app/cli/command_table.hpp"
#include "app/cli/option_parser.hpp"
#include "app/cli/protocol_commands.hpp"
#include "app/device/link_session_sink.hpp"
#include "app/device/session_pipeline.hpp"
#include "app/device/tracking_processor.hpp"
#include "app/protocol/link_streamer.hpp"
#include "app/protocol/link_writer.hpp"
#include "drivers/camera/open_video.hpp"
#include "drivers/camera/video_file_device_camera.hpp"
#include "drivers/serial/termios_serial_port.hpp"

namespace stridecam::cli {
namespace {

constexpr int kDrainTimeoutMs = 60'000;
constexpr int kSinkFinishTimeoutMs = 60'000;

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
  std::string video;
  std::string serial;  // empty: --capture only
  std::string capture;
  std::uint32_t baud = 115200;
  double fps = 0.0;  // 0: the file's
  bool realtime = true;
};

void print_message(const char* what, std::string_view message) {
  std::fprintf(stderr, "stridecam replay: %s%.*s\n", what, static_cast<int>(message.size()),
               message.data());
}

// The options' meaning once they parsed; false (and the reason printed) otherwise.
bool read_options(const ParsedOptions& parsed, ReplayOptions& o) {
  if (parsed.positional.size() > 1) {
    print_message("", "only one video may be given");
    return false;
  }
  if (parsed.positional.empty() || (!parsed.has("serial") && !parsed.has("capture"))) {
    std::fprintf(stderr,
                 "stridecam replay: needs a VIDEO and --serial PORT\nusage: stridecam replay %s\n",
                 kReplaySynopsis);
    return false;
  }
  o.video = parsed.positional.front();
  o.serial = parsed.get("serial").value_or("");
  o.capture = parsed.get("capture").value_or("");
  o.realtime = !parsed.has("as-fast-as-possible");
  if (const auto fps = parsed.get("fps")) {
    const Result<double> v = parse_number("fps", *fps, 0.0, 1000.0, "frames per second");
    if (!v.is_ok() || !(v.value() > 0.0)) {
      print_message("", "--fps must be in (0, 1000]");
      return false;
    }
    o.fps = v.value();
  }
  if (const auto baud = parsed.get("baud")) {
    const Result<long long> v = parse_integer("baud", *baud, 0, 4294967295LL, "bits per second");
    o.baud = v.is_ok() ? static_cast<std::uint32_t>(v.value()) : 0;
  }
  if (!drivers::is_supported_baud(o.baud)) {
    print_message("", "--baud must be a standard rate from 9600 to 921600");
    return false;
  }
  return true;
}

int parse(int argc, char** argv, ReplayOptions& o) {
  const auto parsed = parse_options(argc, argv,
                                    {{"serial", true},
                                     {"capture", true},
                                     {"baud", true},
                                     {"fps", true},
                                     {"as-fast-as-possible", false}});
  if (!parsed.is_ok()) {
    print_message("", parsed.status().message());
    return kExitUsage;
  }
  return read_options(parsed.value(), o) ? kExitOk : kExitUsage;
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

void print_plan(const VideoInfo& info, std::uint32_t baud, const protocol::LinkPlan& plan) {
  char frames_text[48];
  if (plan.decimation > 1) {
    std::snprintf(frames_text, sizeof frames_text, "every %u. frame", plan.decimation);
  } else {
    std::snprintf(frames_text, sizeof frames_text, "every frame");
  }
  std::fprintf(stderr,
               "stridecam replay: %dx%d at %.3f fps; link %u baud: %s, %s, %u per packet, worst "
               "case %u of %u bytes/s\n",
               info.width, info.height, info.fps, baud, mode_text(plan.mode), frames_text,
               plan.frames_per_batch, plan.frame_bytes_per_s + plan.control_reserve_bytes_per_s,
               plan.capacity_bytes_per_s);
}

// Where the bytes go: the port (if any), the capture file (if any), both
// through one CapturingPort that the LinkWriter drains the streamer into.
struct ReplayLink {
  protocol::LinkStreamer streamer;
  std::FILE* capture = nullptr;
  std::unique_ptr<drivers::TermiosSerialPort> serial;
  std::unique_ptr<CapturingPort> port;
  std::unique_ptr<protocol::LinkWriter> writer;  // stopped by finish() before the file closes

  ~ReplayLink() {
    if (capture != nullptr) std::fclose(capture);
  }
  // Opens the capture file; false (and the reason printed) if it cannot.
  bool open(const ReplayOptions& o, double fps) {
    if (!o.capture.empty() && (capture = std::fopen(o.capture.c_str(), "wb")) == nullptr) {
      std::fprintf(stderr, "stridecam replay: cannot write '%s': %s\n", o.capture.c_str(),
                   std::strerror(errno));
      return false;
    }
    if (!o.serial.empty())
      serial = std::make_unique<drivers::TermiosSerialPort>(o.serial.c_str(), o.baud);
    port = std::make_unique<CapturingPort>(serial.get(), capture, o.baud);
    streamer.configure({.baud = o.baud, .fps = fps});
    writer = std::make_unique<protocol::LinkWriter>(streamer, *port);
    return true;
  }
  bool finish() {
    const bool drained = writer->stop(kDrainTimeoutMs);
    if (capture != nullptr) std::fclose(capture);
    capture = nullptr;
    return drained;
  }
};

// The device's pipeline, with a video for its camera: nothing to skip while
// exposure settles, and a session number that differs from one replay to the next.
device::PipelineSettings pipeline_settings(const VideoInfo& info) {
  return {.width = info.width,
          .height = info.height,
          .fps = info.fps,
          .exposure_settle_frames = 0,
          .first_session_number = static_cast<std::uint32_t>(std::time(nullptr)),
          .finite_source = true};
}

// Streams one session of the whole video; its summary, and the exit status
// (kExitFailure when the video could not be read to its end).
int stream_video(device::SessionPipeline& pipeline, device::SessionSummary& summary) {
  if (Status s = pipeline.start_session(); !s) {
    print_message("", s.message());
    return kExitFailure;
  }
  device::PipelineProgress progress = pipeline.progress();
  while (!g_interrupted.load() && !progress.source_ended && !progress.camera_lost &&
         !progress.failed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    progress = pipeline.progress();
  }
  summary = pipeline.finish_session(device::SessionEnd::kShutdown);
  if (!progress.camera_lost && !progress.failed) return kExitOk;
  print_message("", pipeline.failure().message());
  return kExitFailure;
}

// The one line every replay ends with; kExitFailure (and why, in one
// sentence) when nothing at all reached the port.
int report(const ReplayOptions& o, ReplayLink& link, const protocol::LinkSessionSink& sink,
           const device::SessionSummary& summary, bool drained) {
  const std::int64_t span_ns = summary.last_timestamp_ns - summary.first_timestamp_ns;
  const stridecam_link_LinkStatus s =
      link.streamer.counters().snapshot(static_cast<std::uint64_t>(span_ns / 1000));
  std::fprintf(stderr,
               "stridecam replay: %u frames (%llu tracked), %u gait events, %u strides: %u sent, "
               "%u decimated, %u dropped, %u pending; %llu bytes sent, %u link overruns, %u "
               "disconnects%s\n",
               s.frames_captured, static_cast<unsigned long long>(summary.counters.valid_frames),
               sink.gait_events(), sink.strides(), s.frames_sent, s.frames_decimated,
               s.frames_dropped, s.frames_pending, static_cast<unsigned long long>(s.bytes_sent),
               s.link_overruns, s.link_disconnects, drained ? "" : " (link did not drain in time)");
  if (s.bytes_sent > 0) return kExitOk;
  std::fprintf(stderr, "stridecam replay: nothing reached '%s': the port never took a byte\n",
               o.serial.c_str());
  return kExitFailure;
}

}  // namespace

int run_replay_command(int argc, char** argv) {
  ReplayOptions o;
  if (const int usage = parse(argc, argv, o); usage != kExitOk) return usage;
  auto video = open_video(o.video, o.fps);
  if (!video.is_ok()) {
    print_message("", video.status().message());
    return kExitFailure;
  }
  const VideoInfo info = video.value()->info();
  if (!(info.fps > 0.0)) {
    std::fprintf(stderr, "stridecam replay: '%s' has no frame rate; give --fps\n", o.video.c_str());
    return kExitUsage;
  }
  ReplayLink link;
  if (!link.open(o, info.fps)) return kExitFailure;
  print_plan(info, o.baud, link.streamer.plan());

  VideoFileDeviceCamera camera(std::move(video.value()), o.realtime);
  device::TrackingProcessor processor({.fps = info.fps});
  protocol::LinkSessionSink sink(link.streamer, {.baud = o.baud, .device_id = "replay"});
  device::NullSessionSink storage;
  device::SessionPipeline pipeline(camera, processor, sink, storage, pipeline_settings(info));
  if (Status s = pipeline.configure(); !s) {
    print_message("", s.message());
    return kExitFailure;
  }
  if (Status s = link.writer->start(); !s) print_message("waiting for the port: ", s.message());
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  device::SessionSummary summary;
  const int status = stream_video(pipeline, summary);
  (void)pipeline.wait_sinks_finished(kSinkFinishTimeoutMs);
  const bool drained = link.finish();
  const int delivered = report(o, link, sink, summary, drained);
  return status != kExitOk ? status : delivered;
}

}  // namespace stridecam::cli
