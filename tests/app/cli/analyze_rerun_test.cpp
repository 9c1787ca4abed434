// `stridecam analyze` into an --out that already holds a result set: a
// failed re-run leaves it untouched, a successful one replaces it whole, and
// a run killed at any moment leaves either the old set or the new one.
#include <signal.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/run_command.hpp"
#include "tests/synth/generator.hpp"

namespace stridecam {
namespace {

namespace fs = std::filesystem;
using testing::fresh_test_dir;
using testing::read_file;
using testing::run_command;
using FileSet = std::map<std::string, std::string>;  // name -> bytes

FileSet files_in(const std::string& dir) {
  FileSet set;
  for (const auto& e : fs::directory_iterator(dir))
    set[e.path().filename().string()] = read_file(e.path().string());
  return set;
}

std::vector<std::string> names(const FileSet& set) {
  std::vector<std::string> out;
  for (const auto& [name, bytes] : set)
    out.push_back(name);
  return out;
}

std::vector<std::string> entries_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string quick_clip(const std::string& dir) {
  auto clip = synth::scenario_by_name("quick");
  EXPECT_TRUE(clip.is_ok());
  EXPECT_TRUE(synth::generate_clip(*clip, dir + "/clip").is_ok());
  return dir + "/clip/video.y4m";
}

// A clip with no runner: analyze fails on it after reading every frame.
std::string empty_clip(const std::string& dir) {
  const std::string path = dir + "/empty.y4m";
  std::string data = "YUV4MPEG2 W64 H48 F120:1 Ip A1:1 C420jpeg\n";
  for (int f = 0; f < 200; ++f)
    data += "FRAME\n" + std::string(64 * 48, '\x50') + std::string(64 * 48 / 2, '\x80');
  std::ofstream(path, std::ios::binary) << data;
  return path;
}

TEST(AnalyzeRerun, AFailedRerunKeepsTheOldSetAndASuccessfulOneReplacesItWhole) {
  const std::string dir = fresh_test_dir("analyze_rerun");
  const std::string video = quick_clip(dir), out = dir + "/out";
  ASSERT_EQ(
      run_command({STRIDECAM_BINARY, "analyze", video, "--out", out, "--fps", "59.94"}).exit_code,
      0);
  const FileSet old_set = files_in(out);
  ASSERT_TRUE(old_set.count("summary.json"));

  const auto failed = run_command({STRIDECAM_BINARY, "analyze", empty_clip(dir), "--out", out});
  EXPECT_EQ(failed.exit_code, 1) << failed.err;
  EXPECT_NE(failed.err.find("no runner"), std::string::npos) << failed.err;
  EXPECT_EQ(files_in(out), old_set) << "a failed re-run changes nothing";
  EXPECT_EQ(entries_in(dir), (std::vector<std::string>{"clip", "empty.y4m", "out"}));

  const auto again = run_command({STRIDECAM_BINARY, "analyze", video, "--out", out});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const FileSet new_set = files_in(out);
  EXPECT_EQ(names(new_set), names(old_set));
  EXPECT_NE(new_set.at("angles.csv"), old_set.at("angles.csv"));
  EXPECT_NE(new_set.at("summary.json"), old_set.at("summary.json"));
  EXPECT_EQ(entries_in(dir), (std::vector<std::string>{"clip", "empty.y4m", "out"}));

  // A folder that holds the user's own files is not analyze's to replace.
  std::ofstream(out + "/notes.txt") << "mine";
  const auto refused = run_command({STRIDECAM_BINARY, "analyze", video, "--out", out});
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  EXPECT_NE(refused.err.find("holds 'notes.txt', which is not one of the results: give a new or "
                             "empty directory (its whole content is replaced)"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(read_file(out + "/notes.txt"), "mine");

  // A failed first run creates no folder.
  const auto first =
      run_command({STRIDECAM_BINARY, "analyze", empty_clip(dir), "--out", dir + "/fresh/results"});
  EXPECT_EQ(first.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir + "/fresh"));
}

// SIGKILL at moments spread over a whole run, the last ones near its end
// (the swap): --out always holds exactly the old set or exactly the new one.
TEST(AnalyzeRerun, AKilledRunLeavesTheOldSetOrTheNewNeverAMix) {
#if defined(STRIDECAM_TEST_EMULATOR)
  GTEST_SKIP() << "timing under an emulator says nothing about the native run";
#endif
  const std::string dir = fresh_test_dir("analyze_rerun_kill");
  const std::string video = quick_clip(dir);
  ASSERT_EQ(run_command({STRIDECAM_BINARY, "analyze", video, "--out", dir + "/new"}).exit_code, 0);
  const FileSet new_set = files_in(dir + "/new");
  const std::string out = dir + "/out";
  const std::vector<std::string> old_args = {STRIDECAM_BINARY, "analyze", video, "--out", out,
                                             "--fps",          "59.94"};
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run_command(old_args).exit_code, 0);
  const double run_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const FileSet old_set = files_in(out);

  std::mt19937 random(25);
  std::uniform_real_distribution<double> late(0.7, 1.1), any(0.0, 1.0);
  int saw_old = 0, saw_new = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const pid_t pid = testing::start_command({STRIDECAM_BINARY, "analyze", video, "--out", out});
    ASSERT_GT(pid, 0);
    const double at = (trial % 2 ? late(random) : any(random)) * run_s;
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const FileSet now = files_in(out);
    if (now == old_set) {
      ++saw_old;
    } else {
      EXPECT_EQ(now, new_set) << "trial " << trial << " killed at " << at << " s: a mix";
      ++saw_new;
    }
    // Back to the old set for the next trial.
    if (now != old_set) {
      ASSERT_EQ(run_command(old_args).exit_code, 0);
    }
  }
  std::printf("killed runs: %d left the old set, %d the new one\n", saw_old, saw_new);
  // The next completed run sweeps what the killed ones left beside --out.
  ASSERT_EQ(run_command({STRIDECAM_BINARY, "analyze", video, "--out", out}).exit_code, 0);
  EXPECT_EQ(files_in(out), new_set);
  EXPECT_EQ(entries_in(dir), (std::vector<std::string>{"clip", "new", "out"}));
}

}  // namespace
}  // namespace stridecam
