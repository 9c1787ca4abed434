// --overlay FILE: the input video again with the fitted model drawn on it
// (the smoothed joints as a stick figure, right red and left blue, the belt
// line, each gait event named for a few frames, and the frame's fit quality
// top right, orange below kLowFit). Host build only: it
// writes through OpenCV's FFmpeg writer (mp4v), first beside the final name,
// renamed when complete. With a lens calibration the joints and the belt
// line (undistorted measurements) are drawn where the lens imaged them.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "algo/core/status.hpp"
#include "algo/gait/gait_analysis.hpp"
#include "algo/gait/tracked_frame.hpp"
#include "app/calibrate/camera_calibration.hpp"

namespace stridecam {

struct OverlayRequest {
  std::string video_path;                 // the analysed input
  double fps_override = 0;                // as analyze --fps
  std::string out_path;                   // empty: no overlay
  std::optional<CameraCalibration> lens;  // the frames' joints are undistorted
};

Status write_overlay_video(const OverlayRequest& request, std::span<const TrackedFrame> frames,
                           const GaitAnalysis& analysis);

}  // namespace stridecam
