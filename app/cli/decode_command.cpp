// stridecam decode PORT|FILE|- [--format csv|json] [--baud N] [--idle-exit S]
//
// Packets go to stdout, one JSON object per line or CSV rows (see
// app/protocol/packet_text.hpp); every rejected frame is one line on stderr
// ("CRC error at byte N, resynced"), and a closing line counts them all.
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>

#include "app/cli/exit_codes.hpp"
#include "app/cli/option_parser.hpp"
#include "app/cli/protocol_commands.hpp"
#include "app/protocol/packet_text.hpp"
#include "app/protocol/stream_decoder.hpp"
#include "drivers/serial/termios_serial_port.hpp"

namespace stridecam::cli {
namespace {

using protocol::DecodeEvent;

std::atomic<bool> g_interrupted{false};
void on_interrupt(int) {
  g_interrupted.store(true);
}

const char* event_text(DecodeEvent event) {
  switch (event) {
    case DecodeEvent::kJoinSkipped:
      return "joined mid-frame, skipped to the next frame";
    case DecodeEvent::kCrcError:
      return "CRC error, resynced";
    case DecodeEvent::kMalformedFrame:
      return "malformed frame (bad COBS), resynced";
    case DecodeEvent::kOversizeFrame:
      return "oversize frame (no delimiter), resynced";
    case DecodeEvent::kVersionMismatch:
      return "unknown protocol version, skipped";
    case DecodeEvent::kDecodeError:
      return "CRC good but not a valid packet, skipped";
    case DecodeEvent::kDuplicate:
      return "duplicate of a packet already received, not printed again";
    case DecodeEvent::kLatePacket:
      return "packet arrived out of order (late), printed";
    case DecodeEvent::kSequenceRestart:
      return "sequence number jumped back: a new stream starts here";
    case DecodeEvent::kTruncatedFrame:
      return "input ended inside a frame, dropped";
    default:
      return "";
  }
}

struct DecodeOptions {
  std::string input;
  bool json = false;
  std::uint32_t baud = 115200;
  double idle_exit_s = 0.0;  // 0: read a port until interrupted
};

constexpr double kMaxIdleExitS = 86400.0;

void usage_error(std::string_view message) {
  std::fprintf(stderr, "stridecam decode: %.*s\nusage: stridecam decode %s\n",
               static_cast<int>(message.size()), message.data(), kDecodeSynopsis);
}

// The values of the options given; false after a usage message.
bool parse_values(const ParsedOptions& p, DecodeOptions& options) {
  if (auto format = p.get("format")) {
    if (*format != "csv" && *format != "json") {
      usage_error("--format must be csv or json");
      return false;
    }
    options.json = *format == "json";
  }
  if (auto text = p.get("baud")) {
    auto baud = parse_integer("baud", *text, 1, 4'000'000, "bits per second");
    if (!baud) {
      usage_error(baud.status().message());
      return false;
    }
    options.baud = static_cast<std::uint32_t>(baud.value());
    if (!drivers::is_supported_baud(options.baud)) {
      usage_error("--baud must be one of 9600 ... 921600 (a standard rate)");
      return false;
    }
  }
  if (auto text = p.get("idle-exit")) {
    auto idle = parse_number("idle-exit", *text, 0, kMaxIdleExitS, "seconds");
    if (!idle) {
      usage_error(idle.status().message());
      return false;
    }
    options.idle_exit_s = idle.value();
  }
  return true;
}

bool parse(int argc, char** argv, DecodeOptions& options) {
  auto parsed = parse_options(argc, argv, {{"format", true}, {"baud", true}, {"idle-exit", true}});
  if (!parsed) {
    usage_error(parsed.status().message());
    return false;
  }
  const ParsedOptions& p = parsed.value();
  if (p.positional.size() > 1) {
    usage_error("only one input may be given");
    return false;
  }
  if (p.positional.empty()) {
    usage_error("no input given");
    return false;
  }
  options.input = p.positional[0];
  return parse_values(p, options);
}

class Printer {
 public:
  explicit Printer(bool json) : json_(json) {}

  void feed(std::span<const std::uint8_t> bytes) {
    decoder_.feed(
        bytes,
        [this](const stridecam_link_Packet& packet, std::uint32_t sequence) {
          text_.clear();
          if (json_) {
            text_.append("{\"seq\":%u,\"type\":\"%s\",\"packet\":", sequence,
                         protocol::packet_type_name(packet));
            protocol::append_packet_json(packet, text_);
            text_.append("}\n");
          } else {
            csv_.append(packet, text_);
          }
          std::fwrite(text_.c_str(), 1, text_.view().size(), stdout);
        },
        [](DecodeEvent event, std::uint64_t offset) {
          std::fprintf(stderr, "decode: byte %llu: %s\n", static_cast<unsigned long long>(offset),
                       event_text(event));
        });
    std::fflush(stdout);
  }

  // The input has ended: a frame left open is reported, then the counts.
  void report() {
    if (decoder_.finish() == DecodeEvent::kTruncatedFrame) {
      std::fprintf(stderr, "decode: byte %llu: %s\n",
                   static_cast<unsigned long long>(decoder_.counters().bytes),
                   event_text(DecodeEvent::kTruncatedFrame));
    }
    const protocol::DecoderCounters& c = decoder_.counters();
    std::fprintf(stderr,
                 "decode: %llu bytes, %llu packets; %llu CRC errors, %llu malformed, %llu "
                 "oversize, %llu truncated, %llu bad packets, %llu resyncs, %llu bytes skipped, "
                 "%llu packets missed (sequence gaps), %llu duplicates, %llu late (out of "
                 "order), %llu sequence restarts\n",
                 static_cast<unsigned long long>(c.bytes),
                 static_cast<unsigned long long>(c.packets),
                 static_cast<unsigned long long>(c.crc_errors),
                 static_cast<unsigned long long>(c.malformed_frames),
                 static_cast<unsigned long long>(c.oversize_frames),
                 static_cast<unsigned long long>(c.truncated_frames),
                 static_cast<unsigned long long>(c.decode_errors) + c.version_mismatches,
                 static_cast<unsigned long long>(c.resyncs),
                 static_cast<unsigned long long>(c.bytes_skipped),
                 static_cast<unsigned long long>(c.packets_missed),
                 static_cast<unsigned long long>(c.duplicates),
                 static_cast<unsigned long long>(c.late_packets),
                 static_cast<unsigned long long>(c.sequence_restarts));
  }

 private:
  bool json_;
  protocol::StreamDecoder decoder_;
  protocol::CsvPacketWriter csv_;
  protocol::TextSink text_;
};

using Clock = std::chrono::steady_clock;

bool idle_too_long(const DecodeOptions& options, Clock::time_point last_byte) {
  return options.idle_exit_s > 0 &&
         std::chrono::duration<double>(Clock::now() - last_byte).count() > options.idle_exit_s;
}

void say_idle_exit(const DecodeOptions& options) {
  std::fprintf(stderr, "stridecam decode: no bytes for %g s (--idle-exit), stopped\n",
               options.idle_exit_s);
}

// Files, pipes and FIFOs: read to the end, or until --idle-exit seconds pass
// without a byte (a pipe or FIFO whose writer stays open never ends).
int decode_stream(int fd, const DecodeOptions& options, Printer& printer) {
  auto last_byte = Clock::now();
  std::uint8_t chunk[4096];
  pollfd readable{fd, POLLIN, 0};
  int read_error = 0;
  while (!g_interrupted.load() && read_error == 0) {
    const int ready = ::poll(&readable, 1, 100);
    if (ready < 0 && errno != EINTR) {
      read_error = errno;
      break;
    }
    if (ready <= 0) {
      if (!idle_too_long(options, last_byte)) continue;
      say_idle_exit(options);
      break;
    }
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n == 0) break;  // the end of the file, or the writer closed the pipe
    if (n < 0) {
      if (errno != EAGAIN && errno != EINTR) read_error = errno;
      continue;
    }
    last_byte = Clock::now();
    printer.feed(std::span(chunk, static_cast<std::size_t>(n)));
  }
  printer.report();
  if (read_error != 0) {
    std::fprintf(stderr, "stridecam decode: read error: %s\n", std::strerror(read_error));
    return kExitFailure;
  }
  return kExitOk;
}

int decode_port(const DecodeOptions& options, Printer& printer) {
  drivers::TermiosSerialPort port(options.input.c_str(), options.baud);
  const Status opened = port.open();
  if (!opened.is_ok()) {
    std::fprintf(stderr, "stridecam decode: %.*s\n", static_cast<int>(opened.message().size()),
                 opened.message().data());
    return kExitFailure;
  }
  auto last_byte = Clock::now();
  std::uint8_t chunk[4096];
  int status = kExitOk;
  while (!g_interrupted.load()) {
    if (!port.wait_readable(100).is_ok()) break;
    const auto got = port.read_some(chunk);
    if (!got.is_ok()) {
      std::fprintf(stderr, "stridecam decode: %.*s\n",
                   static_cast<int>(got.status().message().size()), got.status().message().data());
      status = kExitFailure;
      break;
    }
    if (got.value() > 0) {
      last_byte = Clock::now();
      printer.feed(std::span(chunk, got.value()));
    } else if (idle_too_long(options, last_byte)) {
      say_idle_exit(options);
      break;
    }
  }
  printer.report();
  return status;
}

}  // namespace

int run_decode_command(int argc, char** argv) {
  DecodeOptions options;
  if (!parse(argc, argv, options)) return kExitUsage;
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  auto printer = std::make_unique<Printer>(options.json);

  if (options.input == "-") return decode_stream(STDIN_FILENO, options, *printer);
  struct stat st {};
  if (::stat(options.input.c_str(), &st) != 0) {
    std::fprintf(stderr, "stridecam decode: '%s' does not exist\n", options.input.c_str());
    return kExitFailure;
  }
  if (S_ISCHR(st.st_mode)) return decode_port(options, *printer);
  // Non-blocking, so that a FIFO nobody writes to yet is idle rather than a
  // hang in open(); poll() then waits for its first writer.
  const int fd = ::open(options.input.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    std::fprintf(stderr, "stridecam decode: cannot open '%s': %s\n", options.input.c_str(),
                 std::strerror(errno));
    return kExitFailure;
  }
  const int status = decode_stream(fd, options, *printer);
  ::close(fd);
  return status;
}

}  // namespace stridecam::cli
