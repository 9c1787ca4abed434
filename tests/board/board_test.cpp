#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>

#include "board/board_profile.hpp"
#include "board/systemd/service_notifier.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

TEST(BoardProfile, DetectedFromTheDeviceTreeModel) {
  const std::string dir = testing::fresh_test_dir("board_profile");
  std::ofstream(dir + "/pi5") << "Raspberry Pi 5 Model B Rev 1.0" << '\0';
  std::ofstream(dir + "/pi4") << "Raspberry Pi 4 Model B Rev 1.4" << '\0';
  std::ofstream(dir + "/pc") << "QEMU Virtual Machine";
  ASSERT_NE(board::detect_board(dir + "/pi5"), nullptr);
  EXPECT_EQ(board::detect_board(dir + "/pi5")->gpio_chip, "pinctrl-rp1");
  EXPECT_EQ(board::detect_board(dir + "/pi4")->name, "rpi4");
  EXPECT_EQ(board::detect_board(dir + "/pc"), nullptr);
  EXPECT_EQ(board::detect_board(dir + "/missing"), nullptr);
  EXPECT_EQ(board::find_board("rpi5")->button_line, 17u);
  EXPECT_EQ(board::find_board("rpi3"), nullptr);
}

TEST(SdNotifier, SendsDatagramsToTheNotifySocket) {
  const std::string dir = testing::fresh_test_dir("sd_notify");
  const std::string path = dir + "/notify.sock";
  const int server = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  ASSERT_GE(server, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof address.sun_path);
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);

  SdNotifier notifier(path, /*watchdog_usec=*/10'000'000);
  EXPECT_TRUE(notifier.enabled());
  EXPECT_EQ(notifier.watchdog_period_ns(), 5'000'000'000);
  notifier.ready();
  notifier.watchdog();
  notifier.status("tracking");
  char buffer[256];
  std::string received[3];
  for (auto& message : received) {
    const ssize_t n = ::recv(server, buffer, sizeof buffer, 0);
    ASSERT_GT(n, 0);
    message.assign(buffer, static_cast<std::size_t>(n));
  }
  EXPECT_EQ(received[0], "READY=1");
  EXPECT_EQ(received[1], "WATCHDOG=1");
  EXPECT_EQ(received[2], "STATUS=tracking");
  ::close(server);

  SdNotifier off("", 0);
  EXPECT_FALSE(off.enabled());
  EXPECT_TRUE(off.send("READY=1").is_ok()) << "no socket: nothing to do";
}

}  // namespace
}  // namespace stridecam
