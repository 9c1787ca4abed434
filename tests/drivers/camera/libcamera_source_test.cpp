// The live camera driver on a machine without a camera: it must say so as a
// Status, quickly, without crashing. (On a board with a camera this test skips;
// the first run on a real Pi checks streaming, see docs/design/device.md.)
#include "drivers/camera/libcamera_source.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "drivers/camera/libcamera_probe.hpp"

namespace stridecam {
namespace {

bool board_has_camera() {
  auto cameras = list_cameras();
  return cameras && !cameras->empty();
}

TEST(LibcameraSource, ReportsAMissingCameraAsNotFound) {
  if (board_has_camera()) GTEST_SKIP() << "a camera is attached";
  auto source = LibcameraSource::open(CameraSettings{});
  ASSERT_FALSE(source.is_ok());
  EXPECT_EQ(source.status().code(), StatusCode::kNotFound);
  EXPECT_NE(source.status().message().find("no camera found"), std::string_view::npos);
}

TEST(LibcameraSource, RejectsImpossibleSettingsBeforeTouchingTheCamera) {
  CameraSettings bad;
  bad.buffer_count = 1;
  EXPECT_EQ(LibcameraSource::open(bad).status().code(), StatusCode::kInvalidArgument);
  bad = CameraSettings{};
  bad.fps = 0;
  EXPECT_EQ(LibcameraSource::open(bad).status().code(), StatusCode::kInvalidArgument);
}

TEST(LibcameraSource, ANamedCameraThatDoesNotExistIsNotFound) {
  CameraSettings s;
  s.camera_id = "/base/no/such/camera";
  EXPECT_EQ(LibcameraSource::open(s).status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace stridecam
