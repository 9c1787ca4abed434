#include "tests/support/run_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace stridecam::testing {
namespace {

std::vector<std::string> emulator_prefix() {
  std::vector<std::string> out;
#if defined(STRIDECAM_TEST_EMULATOR)
  std::istringstream words(STRIDECAM_TEST_EMULATOR);
  for (std::string w; words >> w;)
    out.push_back(w);
#endif
  return out;
}

}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fresh_test_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(STRIDECAM_TEST_TMP_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// argv behind the emulator's words, as exec wants it (pointing into *full).
std::vector<char*> exec_args(const std::vector<std::string>& argv, std::vector<std::string>* full) {
  *full = emulator_prefix();
  full->insert(full->end(), argv.begin(), argv.end());
  std::vector<char*> args;
  for (auto& a : *full)
    args.push_back(a.data());
  args.push_back(nullptr);
  return args;
}

int start_command(const std::vector<std::string>& argv) {
  std::vector<std::string> full;
  std::vector<char*> args = exec_args(argv, &full);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  for (int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO})
    posix_spawn_file_actions_addopen(&actions, fd, "/dev/null",
                                     fd == STDIN_FILENO ? O_RDONLY : O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

CommandResult run_command(const std::vector<std::string>& argv) {
  std::vector<std::string> full;
  std::vector<char*> args = exec_args(argv, &full);

  const std::string base = fresh_test_dir("run_command_" + std::to_string(::getpid()));
  const std::string out_path = base + "/out", err_path = base + "/err";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  CommandResult result;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) == 0) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  posix_spawn_file_actions_destroy(&actions);
  result.out = read_file(out_path);
  result.err = read_file(err_path);
  std::filesystem::remove_all(base);
  return result;
}

}  // namespace stridecam::testing
