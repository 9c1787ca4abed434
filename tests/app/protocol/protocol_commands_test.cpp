// `replay` and `decode` as a user runs them: replay streams a real video on a
// pty exactly as the device would (session start, frames, status, summary),
// and decode reads it back. This clip has the runner in view from its first
// frame, so the device never learns a background: every frame is invalid and
// no event or stride is invented.
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "app/protocol/stream_decoder.hpp"
#include "tests/app/protocol/protocol_fixture.hpp"
#include "tests/app/protocol/stream_builder.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam::protocol {
namespace {

const std::string kTool = PROTOCOL_COMMANDS_TOOL;
const std::string kVideo = STRIDECAM_SHARED_DIR "/data/video/running-side-outdoor.mp4";

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ReplayCommand, StreamsARealVideoOnAPtyAsTheDeviceWould) {
  if (!std::ifstream(kVideo)) GTEST_SKIP() << "no " << kVideo;
  int master = -1, slave = -1;
  char slave_path[128] = {};
  ASSERT_EQ(::openpty(&master, &slave, slave_path, nullptr, nullptr), 0);
  const std::string dir = stridecam::testing::fresh_test_dir("replay_command");
  const std::string capture = dir + "/capture.bin";

  std::atomic<bool> done{false};
  stridecam::testing::CommandResult result;
  std::thread replay([&] {
    result = stridecam::testing::run_command({kTool, "replay", kVideo, "--serial", slave_path,
                                              "--baud", "115200", "--capture", capture});
    done.store(true);
  });
  std::vector<std::uint8_t> received;
  auto quiet_since = std::chrono::steady_clock::now();
  while (!done.load() ||
         std::chrono::steady_clock::now() - quiet_since < std::chrono::milliseconds(300)) {
    pollfd entry{master, POLLIN, 0};
    if (::poll(&entry, 1, 20) <= 0) continue;
    std::uint8_t chunk[4096];
    const ssize_t n = ::read(master, chunk, sizeof chunk);
    if (n <= 0) continue;
    received.insert(received.end(), chunk, chunk + n);
    quiet_since = std::chrono::steady_clock::now();
  }
  replay.join();
  ::close(slave);
  ::close(master);
  ASSERT_EQ(result.exit_code, 0) << result.err;

  StreamDecoder decoder;
  std::uint32_t frames = 0, valid = 0, starts = 0, events = 0, summaries = 0;
  stridecam_link_SessionStart start = stridecam_link_SessionStart_init_zero;
  stridecam_link_SessionSummary summary = stridecam_link_SessionSummary_init_zero;
  decoder.feed(received, [&](const stridecam_link_Packet& p, std::uint32_t) {
    switch (p.which_body) {
      case stridecam_link_Packet_session_start_tag:
        ++starts;
        start = p.body.session_start;
        break;
      case stridecam_link_Packet_frame_tag:
        EXPECT_EQ(p.body.frame.frame, frames) << "frames in order, none missing";
        ++frames;
        valid += p.body.frame.valid ? 1 : 0;
        break;
      case stridecam_link_Packet_gait_event_tag:
      case stridecam_link_Packet_stride_tag:
        ++events;
        break;
      case stridecam_link_Packet_summary_tag:
        ++summaries;
        summary = p.body.summary;
        break;
      default:
        break;
    }
  });
  EXPECT_EQ(decoder.counters().resyncs, 0U);
  EXPECT_EQ(starts, 1U);
  EXPECT_EQ(start.processing_width_px, 480U);
  EXPECT_EQ(start.processing_height_px, 352U);
  EXPECT_NEAR(start.fps_milli, 29970, 40);  // the file says 29.97 or 30
  EXPECT_EQ(start.link_baud, 115200U);
  EXPECT_EQ(start.frame_mode, stridecam_link_FrameMode_FRAME_MODE_FULL_RATE);
  EXPECT_EQ(frames, 47U);
  EXPECT_EQ(valid, 0U) << "no empty background: no invented angles";
  EXPECT_EQ(events, 0U) << "no empty background: no invented events or strides";
  ASSERT_EQ(summaries, 1U);
  EXPECT_EQ(summary.frames, 47U);
  EXPECT_EQ(summary.valid_frames, 0U);
  EXPECT_EQ(summary.link.frames_captured, 47U);
  EXPECT_EQ(summary.link.frames_sent + summary.link.frames_pending, 47U);
  EXPECT_EQ(read_file(capture), received) << "--capture holds exactly the bytes sent";

  const auto decoded = stridecam::testing::run_command({kTool, "decode", capture});
  EXPECT_EQ(decoded.exit_code, 0);
  EXPECT_NE(decoded.out.find("\nframe,46,1.53"), std::string::npos) << decoded.out;
  EXPECT_EQ(decoded.out.rfind("summary,"), decoded.out.rfind('\n', decoded.out.size() - 2) + 1)
      << "the summary comes last, after every frame";
  EXPECT_NE(decoded.err.find("0 CRC errors"), std::string::npos) << decoded.err;
}

TEST(ReplayCommand, DeliveringNothingIsAFailureSaidInOneSentence) {
  if (!std::ifstream(kVideo)) GTEST_SKIP() << "no " << kVideo;
  const auto result = stridecam::testing::run_command(
      {kTool, "replay", kVideo, "--serial", "/nonexistent/tty", "--as-fast-as-possible"});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("47 frames (0 tracked)"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("0 sent, 0 decimated, 47 dropped"), std::string::npos) << result.err;
  const std::string last = result.err.substr(result.err.rfind('\n', result.err.size() - 2) + 1);
  EXPECT_EQ(last,
            "stridecam replay: nothing reached '/nonexistent/tty': the port never took a byte\n");
}

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// Frame packets numbered `sequences`, each carrying its number as its frame.
std::vector<std::uint8_t> numbered_frames(const std::vector<std::uint32_t>& sequences) {
  stridecam_link_Packet p = protocol::testing::make_fixture_packets()[1];
  protocol::testing::StreamBuilder stream;
  for (std::uint32_t sequence : sequences) {
    stream.set_sequence(sequence);
    p.body.frame.frame = sequence;
    stream.append(p);
  }
  return stream.bytes();
}

TEST(DecodeCommand, ReportsLostDuplicatedAndLatePacketsExactly) {
  const std::string dir = stridecam::testing::fresh_test_dir("decode_sequence");
  for (std::uint32_t lost : {1U, 255U, 256U, 300U, 70'000U}) {
    const std::string path = dir + "/lost.bin";
    write_file(path, numbered_frames({0, 1, 2 + lost, 3 + lost}));
    const auto decoded = stridecam::testing::run_command({kTool, "decode", path});
    EXPECT_EQ(decoded.exit_code, 0);
    EXPECT_NE(decoded.err.find(", " + std::to_string(lost) +
                               " packets missed (sequence gaps), 0 duplicates, 0 late"),
              std::string::npos)
        << lost << " lost: " << decoded.err;
  }
  // One duplicate straight after itself, one later, and one packet late.
  const std::string path = dir + "/duplicates.bin";
  write_file(path, numbered_frames({0, 1, 1, 2, 4, 5, 3, 0, 6}));
  const auto decoded = stridecam::testing::run_command({kTool, "decode", path, "--format", "json"});
  EXPECT_EQ(decoded.exit_code, 0);
  EXPECT_NE(decoded.err.find(" 7 packets;"), std::string::npos) << decoded.err;
  EXPECT_NE(decoded.err.find(", 0 packets missed (sequence gaps), 2 duplicates, 1 late (out of "
                             "order), 0 sequence restarts"),
            std::string::npos)
      << decoded.err;
  EXPECT_NE(decoded.err.find("duplicate of a packet already received, not printed again"),
            std::string::npos);
  std::string frames;
  const std::string key = "{\"frame\":{\"frame\":";
  for (std::size_t at = decoded.out.find(key); at != std::string::npos;
       at = decoded.out.find(key, at + 1)) {
    const std::size_t value = at + key.size();
    frames += decoded.out.substr(value, decoded.out.find(',', value) - value) + " ";
  }
  EXPECT_EQ(frames, "0 1 2 4 5 3 6 ") << "each packet printed once, the late one where it came";
}

TEST(DecodeCommand, CountsAFrameCutOffByTheEndOfTheInput) {
  auto bytes = numbered_frames({0, 1});
  bytes.pop_back();  // the last frame's delimiter never arrived
  bytes.pop_back();
  const std::string path = stridecam::testing::fresh_test_dir("decode_truncated") + "/cut.bin";
  write_file(path, bytes);
  const auto decoded = stridecam::testing::run_command({kTool, "decode", path});
  EXPECT_EQ(decoded.exit_code, 0);
  EXPECT_NE(decoded.err.find("input ended inside a frame, dropped"), std::string::npos)
      << decoded.err;
  EXPECT_NE(decoded.err.find(" 1 packets;"), std::string::npos) << decoded.err;
  EXPECT_NE(decoded.err.find(", 1 truncated,"), std::string::npos) << decoded.err;
}

TEST(ProtocolCommands, BadInputIsOneClearLineAndANonZeroExit) {
  const auto missing =
      stridecam::testing::run_command({kTool, "decode", "/nonexistent/capture.bin"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "stridecam decode: '/nonexistent/capture.bin' does not exist\n");
  const auto format = stridecam::testing::run_command({kTool, "decode", "x", "--format", "xml"});
  EXPECT_EQ(format.exit_code, 2);
  const auto no_video = stridecam::testing::run_command(
      {kTool, "replay", "/nonexistent.mp4", "--serial", "/dev/null"});
  EXPECT_EQ(no_video.exit_code, 1);
  EXPECT_NE(no_video.err.find("does not exist"), std::string::npos) << no_video.err;
  const auto bad_baud = stridecam::testing::run_command(
      {kTool, "replay", "/nonexistent.mp4", "--serial", "/dev/null", "--baud", "1234"});
  EXPECT_EQ(bad_baud.exit_code, 2);
}

}  // namespace
}  // namespace stridecam::protocol
