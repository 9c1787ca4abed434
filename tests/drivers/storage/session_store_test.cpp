#include "drivers/storage/session_store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

void append(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::app) << text;
}

TEST(SessionStore, CommitRenamesThePartialFolderWithItsSummary) {
  SessionStore store(testing::fresh_test_dir("session_store_commit"));
  ASSERT_TRUE(store.prepare().is_ok());
  auto dir = store.begin_session("board = rpi4\n");
  ASSERT_TRUE(dir.is_ok()) << dir.status().message();
  EXPECT_EQ(std::filesystem::path(dir.value()).filename(), "session-000001.partial");
  EXPECT_EQ(stridecam::testing::read_file(dir.value() + "/config.txt"), "board = rpi4\n");
  EXPECT_TRUE(store.committed_sessions().empty()) << "an open session is not complete";
  auto done = store.commit_session(dir.value(), "{}\n");
  ASSERT_TRUE(done.is_ok()) << done.status().message();
  EXPECT_EQ(std::filesystem::path(done.value()).filename(), "session-000001");
  EXPECT_EQ(stridecam::testing::read_file(done.value() + "/summary.json"), "{}\n");
  EXPECT_FALSE(std::filesystem::exists(dir.value()));
  auto second = store.begin_session("");
  ASSERT_TRUE(second.is_ok());
  EXPECT_EQ(std::filesystem::path(second.value()).filename(), "session-000002.partial");
}

TEST(SessionStore, RecoveryKeepsWhatWasFlushedCutsTheTornRowAndLeavesOthersAlone) {
  const std::string root = testing::fresh_test_dir("session_store_recover");
  SessionStore store(root);
  ASSERT_TRUE(store.prepare().is_ok());
  auto first = store.begin_session("a\n");
  ASSERT_TRUE(first.is_ok());
  append(first.value() + "/angles.csv", "frame,x\n0,1\n1,2\n");
  auto committed = store.commit_session(first.value(), "{\"ok\": 1}\n");
  ASSERT_TRUE(committed.is_ok());
  const std::string first_angles = stridecam::testing::read_file(committed.value() + "/angles.csv");

  auto interrupted = store.begin_session("b\n");
  ASSERT_TRUE(interrupted.is_ok());
  append(interrupted.value() + "/angles.csv", "frame,x\n0,1\n1,2\n2,3\n3,");  // torn last row
  append(interrupted.value() + "/events.csv", "time_s,event\n0.0,start\n");

  std::string seen_dir;
  auto recovered = store.recover_interrupted([&](const std::string& dir) {
    seen_dir = dir;
    return std::string("{\"recovered\": true}\n");
  });
  ASSERT_TRUE(recovered.is_ok()) << recovered.status().message();
  ASSERT_EQ(recovered->size(), 1u);
  EXPECT_EQ(seen_dir, interrupted.value());
  const RecoveredSession& r = recovered->front();
  EXPECT_EQ(std::filesystem::path(r.dir).filename(), "session-000002");
  EXPECT_EQ(r.bytes_cut, 2u);
  EXPECT_EQ(r.csv_rows, 4u);  // 3 angle rows + 1 event row
  EXPECT_EQ(stridecam::testing::read_file(r.dir + "/angles.csv"), "frame,x\n0,1\n1,2\n2,3\n");
  EXPECT_EQ(stridecam::testing::read_file(r.dir + "/summary.json"), "{\"recovered\": true}\n");
  EXPECT_EQ(stridecam::testing::read_file(committed.value() + "/angles.csv"), first_angles);
  EXPECT_EQ(stridecam::testing::read_file(committed.value() + "/summary.json"), "{\"ok\": 1}\n");
  EXPECT_EQ(store.committed_sessions().size(), 2u);
  auto again = store.recover_interrupted([](const std::string&) { return std::string(); });
  ASSERT_TRUE(again.is_ok());
  EXPECT_TRUE(again->empty());
}

TEST(SessionStore, RecoveryOfAHeaderWithoutItsNewlineKeepsTheHeader) {
  const std::string root = testing::fresh_test_dir("session_store_recover_header");
  SessionStore store(root);
  ASSERT_TRUE(store.prepare().is_ok());
  auto interrupted = store.begin_session("c\n");
  ASSERT_TRUE(interrupted.is_ok());
  const std::string header = "frame,time_s,valid,trunk";
  append(interrupted.value() + "/angles.csv", header);  // the power cut took its '\n'
  append(interrupted.value() + "/events.csv", "time_s,event\n0.0,sta");
  auto recovered = store.recover_interrupted([](const std::string&) { return std::string(); });
  ASSERT_TRUE(recovered.is_ok()) << recovered.status().message();
  ASSERT_EQ(recovered->size(), 1u);
  const RecoveredSession& r = recovered->front();
  EXPECT_EQ(stridecam::testing::read_file(r.dir + "/angles.csv"), header + "\n")
      << "a valid CSV: its header, no rows";
  EXPECT_EQ(stridecam::testing::read_file(r.dir + "/events.csv"), "time_s,event\n")
      << "a torn data row is still cut";
  EXPECT_EQ(r.csv_rows, 0u);
  EXPECT_EQ(r.bytes_cut, 7u);
}

TEST(TrimTornCsv, AnEmptyFileStaysEmptyAndACompleteOneUntouched) {
  const std::string dir = testing::fresh_test_dir("trim_torn_csv");
  append(dir + "/empty.csv", "");
  append(dir + "/whole.csv", "a,b\n1,2\n");
  EXPECT_EQ(trim_torn_csv(dir + "/empty.csv").value(), 0u);
  EXPECT_EQ(stridecam::testing::read_file(dir + "/empty.csv"), "");
  EXPECT_EQ(trim_torn_csv(dir + "/whole.csv").value(), 0u);
  EXPECT_EQ(stridecam::testing::read_file(dir + "/whole.csv"), "a,b\n1,2\n");
}

TEST(TrimTornTail, FileWithoutNewlineBecomesEmpty) {
  const std::string dir = testing::fresh_test_dir("trim_torn_tail");
  append(dir + "/x.csv", "no newline");
  auto cut = trim_torn_tail(dir + "/x.csv");
  ASSERT_TRUE(cut.is_ok());
  EXPECT_EQ(cut.value(), 10u);
  EXPECT_EQ(stridecam::testing::read_file(dir + "/x.csv"), "");
}

}  // namespace
}  // namespace stridecam
