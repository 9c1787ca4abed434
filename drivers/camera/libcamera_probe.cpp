#include "drivers/camera/libcamera_probe.hpp"

#include <cstdlib>
#include <cstring>
#include <memory>

#include <libcamera/camera.h>
#include <libcamera/camera_manager.h>
#include <libcamera/property_ids.h>

namespace stridecam {

Result<std::vector<CameraDescription>> list_cameras() {
  // libcamera logs INFO lines to stderr by default; keep a user's own setting.
  ::setenv("LIBCAMERA_LOG_LEVELS", "*:ERROR", 0);
  auto manager = std::make_unique<libcamera::CameraManager>();
  if (const int ret = manager->start(); ret != 0) {
    return Status::error(StatusCode::kUnavailable, "libcamera could not start: %s",
                         std::strerror(-ret));
  }
  std::vector<CameraDescription> out;
  for (const auto& camera : manager->cameras()) {
    CameraDescription d;
    d.id = camera->id();
    if (const auto model = camera->properties().get(libcamera::properties::Model)) d.model = *model;
    out.push_back(std::move(d));
  }
  manager->stop();
  return out;
}

}  // namespace stridecam
