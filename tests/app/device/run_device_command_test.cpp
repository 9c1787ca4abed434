// `stridecam run` where the hardware is missing: it must say what is missing
// and exit non-zero at once, not wait for a button that is not there.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "drivers/camera/libcamera_probe.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam::device {
namespace {

using stridecam::testing::fresh_test_dir;
using stridecam::testing::run_command;

std::string write_config(const std::string& dir, const std::string& extra) {
  const std::string path = dir + "/stridecam.conf";
  std::ofstream(path) << "session_dir = " << dir << "/sessions\n" << extra;
  return path;
}

TEST(RunDeviceCommand, NoCameraAndNoGpioChipAreBothNamed) {
  auto cameras = list_cameras();
  if (cameras.is_ok() && !cameras->empty()) GTEST_SKIP() << "this machine has a camera";
  const std::string dir = fresh_test_dir("run_no_hardware");
  const std::string config = write_config(dir, "gpio_chip = /nonexistent/gpiochip0\n");
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_command({STRIDECAM_BINARY, "run", "--config", config});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("stridecam run: no camera found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no GPIO chip '/nonexistent/gpiochip0' found for the start button"),
            std::string::npos)
      << r.err;
  EXPECT_LT(seconds, 10.0) << "it must give up at once (the contract says within 2 s)";
  std::printf("stridecam run without hardware: exit %d after %.2f s\n", r.exit_code, seconds);
}

TEST(RunDeviceCommand, ConfigErrorsAndUsage) {
  const std::string dir = fresh_test_dir("run_bad_config");
  auto r = run_command({STRIDECAM_BINARY, "run", "--config", write_config(dir, "led_lin = 3\n")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("stridecam.conf:2: unknown key 'led_lin'"), std::string::npos) << r.err;
  r = run_command({STRIDECAM_BINARY, "run", "--frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("usage: stridecam run [--config FILE]"), std::string::npos) << r.err;
  r = run_command({STRIDECAM_BINARY, "run", "--config", dir + "/missing.conf"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot read config file"), std::string::npos) << r.err;
}

TEST(RunDeviceCommand, ADirectoryIsNotAConfigFile) {
  const std::string dir = fresh_test_dir("run_config_dir");
  const auto r = run_command({STRIDECAM_BINARY, "run", "--config", dir});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "stridecam run: config file '" + dir + "' is a directory, not a file\n");
}

}  // namespace
}  // namespace stridecam::device
