// Removes lens distortion from every frame before segmentation, so the body
// model's straight segments and the calibration's plane scale hold across the
// image. The remap tables are built once in configure(); apply() writes into
// a view the caller owns and never allocates.
#pragma once

#include <opencv2/core.hpp>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "app/calibrate/camera_calibration.hpp"

namespace stridecam {

class FrameUndistorter {
 public:
  // The video must have the calibrated image size (a calibration is only valid
  // for the sensor mode it was made in).
  Status configure(const CameraCalibration& calibration, int width_px, int height_px);
  // out: same size as in, caller-owned.
  void apply(ConstGrayView in, GrayView out) const;

 private:
  cv::Mat map_x_, map_y_;  // CV_32FC1: source position of each output pixel
};

}  // namespace stridecam
