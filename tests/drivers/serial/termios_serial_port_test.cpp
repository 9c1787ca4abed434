// The termios driver on real pty pairs: raw 8N1 at the requested baud,
// non-blocking writes, and a device that vanishes and comes back (a pty
// stands in for a USB-serial adapter, a symlink for its /dev/serial/by-id name).
#include "drivers/serial/termios_serial_port.hpp"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace stridecam::drivers {
namespace {

struct Pty {
  int master = -1;
  int slave = -1;
  std::string path;

  Pty() {
    char name[128] = {};
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) {
      std::printf("skipped: no pty available\n");
      std::exit(77);
    }
    path = name;
  }
  ~Pty() { close(); }
  void close() {
    if (slave >= 0) ::close(slave);
    if (master >= 0) ::close(master);
    slave = master = -1;
  }
};

std::vector<std::uint8_t> read_master(int fd, std::size_t wanted) {
  std::vector<std::uint8_t> got;
  std::uint8_t chunk[256];
  for (int tries = 0; tries < 200 && got.size() < wanted; ++tries) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n > 0)
      got.insert(got.end(), chunk, chunk + n);
    else
      ::usleep(1000);
  }
  return got;
}

TEST(TermiosSerialPort, OpensRaw8N1AtTheRequestedBaud) {
  Pty pty;
  TermiosSerialPort port(pty.path.c_str(), 115200);
  ASSERT_TRUE(port.open().is_ok());
  EXPECT_TRUE(port.is_open());
  termios tio{};
  ASSERT_EQ(::tcgetattr(pty.slave, &tio), 0);
  EXPECT_EQ(::cfgetospeed(&tio), static_cast<speed_t>(B115200));
  EXPECT_EQ(tio.c_lflag & (ICANON | ECHO | ISIG), 0U);
  EXPECT_EQ(tio.c_oflag & OPOST, 0U) << "no \\n -> \\r\\n translation";
  EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(tio.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0U);
}

TEST(TermiosSerialPort, WritesAndReadsEveryByteValueUnchanged) {
  Pty pty;
  TermiosSerialPort port(pty.path.c_str(), 921600);
  ASSERT_TRUE(port.open().is_ok());
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i)
    all[i] = static_cast<std::uint8_t>(i);
  auto written = port.write_some(all);
  ASSERT_TRUE(written.is_ok());
  EXPECT_EQ(written.value(), all.size());
  EXPECT_EQ(read_master(pty.master, all.size()), all);

  ASSERT_EQ(::write(pty.master, all.data(), all.size()), 256);
  std::vector<std::uint8_t> back;
  std::uint8_t chunk[512];
  for (int tries = 0; tries < 100 && back.size() < 256; ++tries) {
    ASSERT_TRUE(port.wait_readable(20).is_ok());
    auto got = port.read_some(chunk);
    ASSERT_TRUE(got.is_ok());
    back.insert(back.end(), chunk, chunk + got.value());
  }
  EXPECT_EQ(back, all);
}

TEST(TermiosSerialPort, AFullDeviceBufferMakesWritesReturnZeroInsteadOfBlocking) {
  Pty pty;
  TermiosSerialPort port(pty.path.c_str(), 9600);
  ASSERT_TRUE(port.open().is_ok());
  std::vector<std::uint8_t> block(4096, 0x5A);
  std::size_t total = 0;
  bool saw_full = false;
  for (int i = 0; i < 1000 && !saw_full; ++i) {  // nobody reads the master
    auto written = port.write_some(block);
    ASSERT_TRUE(written.is_ok());
    total += written.value();
    saw_full = written.value() == 0;
  }
  EXPECT_TRUE(saw_full) << "wrote " << total << " bytes without the buffer filling";
  EXPECT_TRUE(port.wait_writable(10).is_ok());
}

TEST(TermiosSerialPort, RejectsUnsupportedBaudAndMissingDevices) {
  Pty pty;
  TermiosSerialPort odd(pty.path.c_str(), 12345);
  EXPECT_EQ(odd.open().code(), StatusCode::kInvalidArgument);
  TermiosSerialPort missing("/dev/stridecam-no-such-port", 115200);
  EXPECT_EQ(missing.open().code(), StatusCode::kNotFound);
  const std::string not_tty = std::string(STRIDECAM_TEST_TMP_DIR) + "/not-a-tty";
  std::filesystem::create_directories(STRIDECAM_TEST_TMP_DIR);
  std::FILE* f = std::fopen(not_tty.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  TermiosSerialPort file(not_tty.c_str(), 115200);
  EXPECT_EQ(file.open().code(), StatusCode::kInvalidArgument);
  for (std::uint32_t baud : {9600U, 19200U, 38400U, 57600U, 115200U, 230400U, 460800U, 921600U}) {
    EXPECT_TRUE(is_supported_baud(baud)) << baud;
  }
  EXPECT_FALSE(is_supported_baud(4800));
}

TEST(TermiosSerialPort, SurvivesTheDeviceBeingUnpluggedAndReplugged) {
  const std::string link = std::string(STRIDECAM_TEST_TMP_DIR) + "/ttyUSB-stridecam-test";
  std::filesystem::create_directories(STRIDECAM_TEST_TMP_DIR);
  std::filesystem::remove(link);
  auto first = std::make_unique<Pty>();
  std::filesystem::create_symlink(first->path, link);
  TermiosSerialPort port(link.c_str(), 115200);
  ASSERT_TRUE(port.open().is_ok());
  const std::uint8_t hello[] = {1, 2, 3};
  ASSERT_TRUE(port.write_some(hello).is_ok());

  // Unplug: the device side goes away (as the kernel hangs up a removed USB tty).
  ::close(first->master);
  first->master = -1;
  bool failed = false;
  for (int i = 0; i < 100 && !failed; ++i) {
    auto written = port.write_some(hello);
    failed = !written.is_ok() || !port.wait_writable(5).is_ok();
  }
  EXPECT_TRUE(failed) << "a write to a vanished device is an error";
  EXPECT_FALSE(port.is_open());
  first.reset();
  std::filesystem::remove(link);
  EXPECT_EQ(port.open().code(), StatusCode::kNotFound) << "absent while unplugged";

  // Replug: the same name comes back on a new device.
  Pty second;
  std::filesystem::create_symlink(second.path, link);
  ASSERT_TRUE(port.open().is_ok());
  ASSERT_TRUE(port.write_some(hello).is_ok());
  EXPECT_EQ(read_master(second.master, 3), std::vector<std::uint8_t>(hello, hello + 3));
  std::filesystem::remove(link);
}

}  // namespace
}  // namespace stridecam::drivers
