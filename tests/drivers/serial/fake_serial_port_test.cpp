#include "drivers/serial/fake_serial_port.hpp"

#include <gtest/gtest.h>

namespace stridecam::drivers {
namespace {

TEST(FakeSerialPort, AcceptsAtMostBytesPerWriteAndRecordsThem) {
  FakeSerialPort port(9600, 8, 3);
  ASSERT_TRUE(port.open().is_ok());
  const std::uint8_t bytes[] = {1, 2, 3, 4, 5};
  auto written = port.write_some(bytes);
  ASSERT_TRUE(written.is_ok());
  EXPECT_EQ(written.value(), 3U);
  EXPECT_EQ(port.written().size(), 3U);
  EXPECT_EQ(port.written()[2], 3);
}

TEST(FakeSerialPort, UnplugFailsTheNextWriteAndOpenUntilReplug) {
  FakeSerialPort port(9600, 64, 64);
  ASSERT_TRUE(port.open().is_ok());
  port.unplug();
  const std::uint8_t bytes[] = {1};
  EXPECT_FALSE(port.write_some(bytes).is_ok());
  EXPECT_FALSE(port.is_open());
  EXPECT_EQ(port.open().code(), StatusCode::kNotFound);
  port.replug();
  EXPECT_TRUE(port.open().is_ok());
  EXPECT_EQ(port.open_count(), 2U);
}

}  // namespace
}  // namespace stridecam::drivers
