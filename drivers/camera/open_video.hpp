// Opens a recorded video: .y4m through the built-in reader (every build),
// anything else through FFmpeg/OpenCV where the build has it (host).
#pragma once

#include <memory>
#include <string>

#include "drivers/camera/frame_source.hpp"

namespace stridecam {

// fps_override > 0 replaces the file's frame rate.
Result<std::unique_ptr<FrameSource>> open_video(const std::string& path, double fps_override);

}  // namespace stridecam
