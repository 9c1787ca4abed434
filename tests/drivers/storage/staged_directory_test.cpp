#include "drivers/storage/staged_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

namespace fs = std::filesystem;
using testing::fresh_test_dir;
using testing::read_file;

constexpr std::string_view kOwn[] = {"a.csv", "b.json"};

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// DIR/out holding an old set, a.csv ("old a") and the given other file.
void make_old_set(const std::string& dir, const std::string& other, const std::string& text) {
  fs::create_directory(dir + "/out");
  write(dir + "/out/a.csv", "old a");
  write(dir + "/out/" + other, text);
}

TEST(StagedDirectory, ACommitReplacesTheWholeSet) {
  const std::string dir = fresh_test_dir("staged_replace");
  make_old_set(dir, "b.json", "old b");
  StagedDirectory staged;
  ASSERT_TRUE(staged.open(dir + "/out", kOwn).is_ok());
  write(staged.staging_path() + "/a.csv", "new a");
  EXPECT_EQ(read_file(dir + "/out/a.csv"), "old a") << "nothing changes before the commit";
  ASSERT_TRUE(staged.commit().is_ok());
  EXPECT_EQ(read_file(dir + "/out/a.csv"), "new a");
  EXPECT_FALSE(fs::exists(dir + "/out/b.json")) << "the old set goes whole";
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out"}) << "no staging folder left";
}

TEST(StagedDirectory, AnUncommittedSetLeavesTheOldOneAndNoFolders) {
  const std::string dir = fresh_test_dir("staged_discard");
  fs::create_directory(dir + "/out");
  write(dir + "/out/a.csv", "old a");
  {
    StagedDirectory staged;
    ASSERT_TRUE(staged.open(dir + "/out", kOwn).is_ok());
    write(staged.staging_path() + "/a.csv", "new a");
  }
  EXPECT_EQ(read_file(dir + "/out/a.csv"), "old a");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out"});
  {
    StagedDirectory staged;  // into folders that do not exist yet
    ASSERT_TRUE(staged.open(dir + "/new/deeper/out", kOwn).is_ok());
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out"}) << "a failed run creates no folder";
  StagedDirectory staged;
  ASSERT_TRUE(staged.open(dir + "/new/deeper/out", kOwn).is_ok());
  write(staged.staging_path() + "/b.json", "{}");
  ASSERT_TRUE(staged.commit().is_ok());
  EXPECT_EQ(read_file(dir + "/new/deeper/out/b.json"), "{}");
}

TEST(StagedDirectory, AFolderHoldingOtherFilesIsRefused) {
  const std::string dir = fresh_test_dir("staged_foreign");
  make_old_set(dir, "notes.txt", "mine");
  StagedDirectory staged;
  const Status s = staged.open(dir + "/out", kOwn);
  ASSERT_FALSE(s.is_ok());
  EXPECT_EQ(std::string(s.message()),
            "output directory '" + dir +
                "/out' holds 'notes.txt', which is not one of the results: give a new or empty "
                "directory (its whole content is replaced)");
  EXPECT_EQ(read_file(dir + "/out/notes.txt"), "mine");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out"});
}

TEST(StagedDirectory, LitterOfAKilledRunIsRemovedByTheNext) {
  const std::string dir = fresh_test_dir("staged_litter");
  fs::create_directory(dir + "/out");
  write(dir + "/out/.a.csv.partial", "torn");  // an older writer's per-file rename
  // No process has pid 2^22 + 1 (above Linux's pid_max default of 2^22).
  fs::create_directory(dir + "/.out.staging-4194305");
  write(dir + "/.out.staging-4194305/a.csv", "half");
  StagedDirectory staged;
  ASSERT_TRUE(staged.open(dir + "/out", kOwn).is_ok());
  write(staged.staging_path() + "/a.csv", "new a");
  ASSERT_TRUE(staged.commit().is_ok());
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out"});
  EXPECT_EQ(names_in(dir + "/out"), std::vector<std::string>{"a.csv"});
}

}  // namespace
}  // namespace stridecam
