// Renders frame i of a clip: background, soft shadow, runner, lens
// distortion, brightness drift and sensor noise, plus the frame's truth.
// Buffers are sized in configure(); render() reuses them. Frames can be
// rendered in any order and come out the same (per-frame random streams).
#pragma once

#include <opencv2/core.hpp>

#include "tests/synth/angles.hpp"
#include "tests/synth/body.hpp"
#include "tests/synth/loop.hpp"
#include "tests/synth/scene.hpp"

namespace stridecam::synth {

struct FrameTruth {
  bool valid = false;  // runner in view
  PointSet pose{};     // runner-frame metres
  Angles angles{};
};

// Loads options.motion (or the Fukuchi trial in the data dir) and prepares it.
Status load_prepared_motion(const ClipOptions& options, Motion* motion);

class ClipRenderer {
 public:
  Status configure(const ClipOptions& options, const Motion* motion, const MotionLoop* loop);
  int frame_count() const { return frames_; }
  int empty_frames() const { return empty_frames_; }
  const SceneGeometry& geometry() const { return geometry_; }
  double gain_at(double t_s) const;
  // Loop time of frame i (valid frames only).
  double loop_time(int i) const {
    return i / options_.fps - options_.empty_s + options_.phase_offset_s;
  }

  void render(int i, FrameTruth* truth);
  const cv::Mat& frame() const { return frame_; }    // BGR, image size
  const cv::Mat& mask() const { return mask_out_; }  // 0 / 255
  // Domain clips: 255 where the contact shadow darkens the belt by 5 % or
  // more and the runner is not in front of it; empty otherwise.
  const cv::Mat& shadow_mask() const { return shadow_out_; }

 private:
  cv::Rect image_rect_of(const cv::Rect& canvas_rect) const;
  void configure_shadow(double strength, double softness);
  cv::Rect apply_shadow(const PointSet& pose);  // darkens canvas_; returns the canvas rect
  // Motion blur: the runner averaged over the exposure, `blur_samples_` poses.
  cv::Rect draw_blurred(double loop_time_s, const PointSet& centre, const cv::Rect& shadow_rect);
  void update_shadow_mask(const cv::Rect& shadow_rect);

  ClipOptions options_;
  const Motion* motion_ = nullptr;
  const MotionLoop* loop_ = nullptr;
  SceneGeometry geometry_;
  Colors colors_;
  BodyPainter painter_;
  int frames_ = 0, empty_frames_ = 0;
  cv::Mat background_, canvas_, mask_canvas_;  // canvas size
  cv::Mat background_out_, out_, mask_out_;    // image size (distorted)
  cv::Mat map_x_, map_y_, noise_, shadow_keep_, frame_;
  cv::Rect dirty_canvas_, dirty_out_;
  // Domain clips only.
  int blur_samples_ = 1;
  cv::Mat shadow_keep1_, shadow_canvas_, shadow_out_, blur_acc_, blur_scratch_, blur_mask_;
  cv::Mat balanced_;
  cv::Rect shadow_dirty_, shadow_keep_rect_;
  double flicker_phase_ = 0.0;
};

}  // namespace stridecam::synth
