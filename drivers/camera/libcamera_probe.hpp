// Asks libcamera which cameras the board has. The live camera driver (a
// FrameSource over libcamera requests) builds on the same CameraManager.
#pragma once

#include <string>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam {

struct CameraDescription {
  std::string id;     // libcamera's stable id, e.g. "/base/soc/i2c0mux/i2c@1/imx708@1a"
  std::string model;  // sensor model where libcamera reports it
};

// An empty list is not an error: the caller says "no camera" in its own words.
Result<std::vector<CameraDescription>> list_cameras();

}  // namespace stridecam
