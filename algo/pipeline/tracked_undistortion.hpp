// `analyze --calibration`: the clip is tracked as the lens recorded it and
// the tracked landmarks are undistorted afterwards. The gait geometry (belt
// line, foot clearance, the stance foot's speed) and the contract's angles
// are then measured in the undistorted image, where the calibration's plane
// scale holds. Remapping the frames instead resamples the shoe and sole the
// segmenter and the tracker depend on (measured on the generator's 1080p
// wide-lens clip: stances split into extra events and the ankles got worse).
#pragma once

#include <span>

#include "algo/body/body_model.hpp"
#include "algo/core/status.hpp"
#include "algo/gait/tracked_frame.hpp"
#include "algo/lens/lens_model.hpp"

namespace stridecam {

// A calibration holds only for the sensor mode it was made in.
Status check_calibration_fits(const CameraCalibration& calibration, int width_px, int height_px);

// Every valid frame's joints move to their undistorted positions and its
// angles change by what the contract's axes between those joints change
// (so angles stay continuous in time). `facing`: the tracked runner's.
void undistort_tracked_frames(const CameraCalibration& calibration, Facing facing,
                              std::span<TrackedFrame> frames);

// The joints alone, for frames whose angles are already the running plane's.
void undistort_joints(const CameraCalibration& calibration, TrackedFrame& frame);

// Where the lens imaged an undistorted joint (to draw on the recorded video).
PixelPoint distorted_point(const CameraCalibration& calibration, PixelPoint undistorted);

}  // namespace stridecam
