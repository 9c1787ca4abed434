#include "drivers/storage/buffered_appender.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

TEST(BufferedAppender, RecordsReachTheFileOnlyOnFlush) {
  const std::string dir = testing::fresh_test_dir("buffered_appender_flush");
  BufferedAppender out(std::make_unique<PosixAppendFile>(), 64);
  ASSERT_TRUE(out.open(dir + "/a.csv").is_ok());
  ASSERT_TRUE(out.append("one\n").is_ok());
  EXPECT_EQ(stridecam::testing::read_file(dir + "/a.csv"), "");
  ASSERT_TRUE(out.flush().is_ok());
  EXPECT_EQ(stridecam::testing::read_file(dir + "/a.csv"), "one\n");
  // A record that does not fit the buffer's rest flushes what is there first.
  const std::string big(61, 'x');
  ASSERT_TRUE(out.append("two\n").is_ok());
  ASSERT_TRUE(out.append(big).is_ok());
  EXPECT_EQ(stridecam::testing::read_file(dir + "/a.csv"), "one\ntwo\n");
  ASSERT_TRUE(out.close().is_ok());
  EXPECT_EQ(stridecam::testing::read_file(dir + "/a.csv"), "one\ntwo\n" + big);
  EXPECT_EQ(out.records_written(), 3u);
}

TEST(BufferedAppender, FullDiskStopsAtARecordBoundaryAndRefusesTheRest) {
  const std::string dir = testing::fresh_test_dir("buffered_appender_full");
  LimitedDisk disk(25);  // room for 6 records of 4 bytes and one torn byte
  BufferedAppender out(std::make_unique<LimitedAppendFile>(disk), 8);
  ASSERT_TRUE(out.open(dir + "/a.csv").is_ok());
  int accepted = 0, refused = 0;
  for (int i = 0; i < 20; ++i) {
    const Status s = out.append("row\n");
    if (s.is_ok()) {
      ++accepted;
    } else {
      EXPECT_EQ(s.code(), StatusCode::kResourceExhausted);
      ++refused;
    }
  }
  (void)out.close();
  EXPECT_TRUE(out.disk_full());
  const std::string text = stridecam::testing::read_file(dir + "/a.csv");
  EXPECT_EQ(text.size() % 4, 0u) << "the torn record was cut off";
  EXPECT_EQ(text.size(), 24u);
  EXPECT_EQ(out.records_written(), 6u);
  EXPECT_EQ(out.records_written() + out.records_refused(), 20u);
  EXPECT_GT(refused, 0);
  EXPECT_GE(accepted, 6);
}

}  // namespace
}  // namespace stridecam
