// `stridecam decode` on a FIFO, run as a user runs it: --idle-exit ends the
// read when no byte comes, whether a writer holds the FIFO open or none has
// opened it yet.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kHangLimit = std::chrono::seconds(8);

// Unblocks a decode that ignores --idle-exit, so the test fails instead of
// hanging: after kHangLimit it closes the held writer and passes through once
// as a writer itself.
class HangBreaker {
 public:
  HangBreaker(std::string fifo, int held_writer)
      : fifo_(std::move(fifo)), held_writer_(held_writer), thread_([this] { run(); }) {}
  ~HangBreaker() {
    done_.store(true);
    thread_.join();
    if (held_writer_ >= 0) ::close(held_writer_);
  }

 private:
  void run() {
    const auto deadline = Clock::now() + kHangLimit;
    while (!done_.load() && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (done_.load()) return;
    if (held_writer_ >= 0) ::close(held_writer_);
    held_writer_ = -1;
    const int fd = ::open(fifo_.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
  }

  std::string fifo_;
  int held_writer_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

std::string make_fifo(const std::string& name) {
  const std::string path = testing::fresh_test_dir(name) + "/phone";
  EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
  return path;
}

void expect_idle_exit(const std::string& fifo) {
  const auto start = Clock::now();
  const auto r = testing::run_command({STRIDECAM_BINARY, "decode", fifo, "--idle-exit", "0.3"});
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(4)) << "--idle-exit was ignored";
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stridecam decode: no bytes for 0.3 s (--idle-exit), stopped\n"),
            std::string::npos)
      << r.err;
}

TEST(Decode, IdleExitEndsAFifoWhoseWriterStaysOpen) {
  const std::string fifo = make_fifo("decode_idle_fifo_writer");
  const int writer =
      ::open(fifo.c_str(), O_RDWR | O_CLOEXEC);  // a writer that never writes nor closes
  ASSERT_GE(writer, 0);
  ASSERT_EQ(::write(writer, "\x01\x02\x00", 3), 3);  // some noise first
  HangBreaker breaker(fifo, writer);
  expect_idle_exit(fifo);
}

TEST(Decode, IdleExitEndsAFifoNobodyOpens) {
  const std::string fifo = make_fifo("decode_idle_fifo_empty");
  HangBreaker breaker(fifo, -1);
  expect_idle_exit(fifo);
}

TEST(Decode, AFifoIsReadToItsEndWithoutIdleExit) {
  const std::string fifo = make_fifo("decode_fifo_end");
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    (void)::write(fd, "\x05\x06\x00", 3);
    ::close(fd);
  });
  const auto r = testing::run_command({STRIDECAM_BINARY, "decode", fifo});
  writer.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("decode: 3 bytes, 0 packets"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("--idle-exit"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace stridecam
