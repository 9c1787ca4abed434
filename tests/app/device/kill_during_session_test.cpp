// kill -9 during a session: the earlier session is untouched, the interrupted
// one is recovered at the next start-up up to its last flush, which is at
// most flush_period (0.5 s) behind the camera.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/device/session_recorder.hpp"
#include "drivers/storage/session_store.hpp"
#include "tests/support/run_command.hpp"

extern char** environ;

namespace stridecam::device {
namespace {

// The highest frame the child reported for session 2, or -1.
long last_reported_frame(const std::string& stdout_path) {
  std::istringstream lines(stridecam::testing::read_file(stdout_path));
  long last = -1;
  for (std::string line; std::getline(lines, line);) {
    int session = 0;
    long frame = 0;
    if (std::sscanf(line.c_str(), "session %d frame %ld", &session, &frame) == 2 && session == 2)
      last = frame;
  }
  return last;
}

TEST(KillDuringSession, EarlierSessionsIntactInterruptedOneRecoveredToItsLastFlush) {
  const std::string dir = stridecam::testing::fresh_test_dir("kill_during_session");
  const std::string store_dir = dir + "/sessions", out_path = dir + "/child.out";
  std::vector<std::string> args;
#if defined(STRIDECAM_TEST_EMULATOR)
  std::istringstream emulator(STRIDECAM_TEST_EMULATOR);
  for (std::string w; emulator >> w;)
    args.push_back(w);
#endif
  args.push_back(STRIDECAM_CHILD_BINARY);
  args.push_back(store_dir);
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  // Session 1 is committed; session 2 has run for 3.3 s: the kill comes
  // between two flushes (every 50 frames at 100 fps).
  SessionStore store(store_dir);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (last_reported_frame(out_path) < 330 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(last_reported_frame(out_path), 330) << "the child did not reach session 2";
  const auto before = store.committed_sessions();
  ASSERT_EQ(before.size(), 1u);
  std::map<std::string, std::string> first_session;
  for (const auto& f : std::filesystem::directory_iterator(before[0]))
    first_session[f.path().filename().string()] = stridecam::testing::read_file(f.path().string());

  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const long last_captured = last_reported_frame(out_path) + 9;  // reports every 10th frame

  auto recovered = store.recover_interrupted(recovered_session_summary);
  ASSERT_TRUE(recovered.is_ok()) << recovered.status().message();
  ASSERT_EQ(recovered->size(), 1u);
  const std::string session2 = recovered->front().dir;
  const std::string angles = stridecam::testing::read_file(session2 + "/angles.csv");
  ASSERT_FALSE(angles.empty());
  EXPECT_EQ(angles.back(), '\n');
  const std::size_t last_row = angles.rfind('\n', angles.size() - 2) + 1;
  const long last_recorded = std::stol(angles.substr(last_row));
  const long lost = last_captured - last_recorded;
  std::printf(
      "kill -9: camera at frame <= %ld, recovered up to frame %ld: %ld frames = %.2f s lost "
      "(100 fps)\n",
      last_captured, last_recorded, lost, static_cast<double>(lost) / 100.0);
  EXPECT_LE(lost, 100) << "at most one second lost";
  EXPECT_GE(lost, 0);
  EXPECT_NE(stridecam::testing::read_file(session2 + "/summary.json").find("\"recovered\": true"),
            std::string::npos);

  for (const auto& [name, text] : first_session)
    EXPECT_EQ(stridecam::testing::read_file(before[0] + "/" + name), text)
        << name << " of the earlier session changed";
  EXPECT_EQ(store.committed_sessions().size(), 2u);
}

}  // namespace
}  // namespace stridecam::device
