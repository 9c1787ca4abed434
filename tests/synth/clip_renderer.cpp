#include "tests/synth/clip_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace stridecam::synth {

Status ClipRenderer::configure(const ClipOptions& o, const Motion* motion, const MotionLoop* loop) {
  options_ = o;
  motion_ = motion;
  loop_ = loop;
  frames_ = static_cast<int>(std::lround(o.seconds * o.fps));
  empty_frames_ = std::min(frames_, static_cast<int>(std::ceil(o.empty_s * o.fps - 1e-9)));
  geometry_.configure(o, motion->subject_height_m);
  colors_ = palette_colors(o.palette);
  painter_.configure(&geometry_, &colors_, o.body, o.facing == Facing::kRight ? kRight : kLeft,
                     motion->subject_height_m);
  render_background(geometry_, o, colors_, &background_);
  background_.copyTo(canvas_);
  mask_canvas_ = cv::Mat::zeros(background_.size(), CV_8UC1);
  const cv::Size image(o.width, o.height);
  if (geometry_.distorted()) {
    geometry_.build_maps(&map_x_, &map_y_);
    cv::remap(background_, background_out_, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    background_out_.copyTo(out_);
    mask_out_ = cv::Mat::zeros(image, CV_8UC1);
  } else {
    out_ = canvas_;
    mask_out_ = mask_canvas_;
  }
  frame_.create(image, CV_8UC3);
  cv::RNG rng(o.seed * 104729 + 3);
  if (o.noise_sigma > 0) {  // a bank larger than the frame, viewed at random offsets
    noise_.create(o.height + 64, o.width + 64, CV_8UC3);
    rng.fill(noise_, cv::RNG::NORMAL, 128.0, o.noise_sigma);
  }
  // Soft shadow below the runner: a blurred ellipse, as a keep-fraction map.
  const int sw = std::max(8, static_cast<int>(1.1 * geometry_.ppm));
  const int sh = std::max(4, static_cast<int>(0.14 * geometry_.ppm));
  cv::Mat alpha = cv::Mat::zeros(sh, sw, CV_32FC1);
  cv::ellipse(alpha, cv::Point(sw / 2, sh / 2), cv::Size(sw * 3 / 8, std::max(1, sh / 4)), 0, 0,
              360, cv::Scalar(1.0), cv::FILLED, cv::LINE_AA);
  const int blur = (std::max(3, sh / 2) | 1);
  cv::GaussianBlur(alpha, alpha, cv::Size(blur * 3 | 1, blur), 0);
  cv::Mat keep = 255.0 * (1.0 - 0.45 * alpha);
  keep.convertTo(keep, CV_8UC1);
  cv::merge(std::vector<cv::Mat>{keep, keep, keep}, shadow_keep_);
  dirty_canvas_ = dirty_out_ = cv::Rect();
  return Status::ok();
}

double ClipRenderer::gain_at(double t) const {
  if (options_.drift_amplitude <= 0) return 1.0;
  const double w = 2 * M_PI * t / options_.drift_period_s;
  return 1.0 + options_.drift_amplitude * (0.8 * std::sin(w) + 0.2 * std::sin(2.7 * w + 1.0));
}

cv::Rect ClipRenderer::image_rect_of(const cv::Rect& r) const {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int k = 0; k <= 8; ++k) {
    const double a = r.x + r.width * k / 8.0, b = r.y + r.height * k / 8.0;
    for (const cv::Point2d& c : {cv::Point2d(a, r.y), cv::Point2d(a, r.y + r.height),
                                 cv::Point2d(r.x, b), cv::Point2d(r.x + r.width, b)}) {
      const cv::Point2d q = geometry_.canvas_to_image(c);
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y),
      y1 = std::max(y1, q.y);
    }
  }
  const cv::Rect out(cvFloor(x0) - 3, cvFloor(y0) - 3, cvCeil(x1 - x0) + 7, cvCeil(y1 - y0) + 7);
  return out & cv::Rect(0, 0, options_.width, options_.height);
}

void ClipRenderer::render(int i, FrameTruth* truth) {
  // Undo the previous frame's runner.
  if (dirty_canvas_.area() > 0) {
    background_(dirty_canvas_).copyTo(canvas_(dirty_canvas_));
    mask_canvas_(dirty_canvas_).setTo(0);
  }
  if (geometry_.distorted() && dirty_out_.area() > 0) {
    background_out_(dirty_out_).copyTo(out_(dirty_out_));
    mask_out_(dirty_out_).setTo(0);
  }
  dirty_canvas_ = dirty_out_ = cv::Rect();
  truth->valid = i >= empty_frames_;
  if (truth->valid) {
    truth->pose = loop_->sample(loop_time(i));
    truth->angles = compute_angles(truth->pose);
    const PointSet& p = truth->pose;
    cv::Rect shadow_rect;
    if (options_.shadow) {
      const double x = 0.5 * (p[kRHip].x() + p[kLHip].x()) - 0.05;
      const cv::Point2d c = geometry_.to_canvas({x, 0.0});
      const cv::Rect r(cvRound(c.x) - shadow_keep_.cols / 2, cvRound(c.y) - shadow_keep_.rows / 2,
                       shadow_keep_.cols, shadow_keep_.rows);
      shadow_rect = r & cv::Rect(0, 0, canvas_.cols, canvas_.rows);
      if (shadow_rect.area() > 0) {
        cv::Mat roi = canvas_(shadow_rect);
        cv::multiply(roi, shadow_keep_(shadow_rect - r.tl()), roi, 1.0 / 255.0);
      }
    }
    dirty_canvas_ = painter_.draw(p, canvas_, mask_canvas_) | shadow_rect;
    if (geometry_.distorted()) {
      dirty_out_ = image_rect_of(dirty_canvas_);
      if (dirty_out_.area() > 0) {
        cv::Mat o = out_(dirty_out_), m = mask_out_(dirty_out_);
        cv::remap(canvas_, o, map_x_(dirty_out_), map_y_(dirty_out_), cv::INTER_LINEAR,
                  cv::BORDER_REPLICATE);
        cv::remap(mask_canvas_, m, map_x_(dirty_out_), map_y_(dirty_out_), cv::INTER_NEAREST,
                  cv::BORDER_CONSTANT, cv::Scalar(0));
      }
    }
  }
  const double gain = gain_at(i / options_.fps);
  if (!noise_.empty()) {
    cv::RNG rng(options_.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(i) * 7919 + 1);
    const cv::Rect view(rng.uniform(0, 64), rng.uniform(0, 64), options_.width, options_.height);
    cv::addWeighted(out_, gain, noise_(view), 1.0, -128.0, frame_);
  } else {
    out_.convertTo(frame_, -1, gain, 0.0);
  }
}

}  // namespace stridecam::synth
