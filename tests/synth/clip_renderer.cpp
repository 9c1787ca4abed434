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
  colors_ = o.look.enabled ? look_colors(o.look) : palette_colors(o.palette);
  painter_.configure(&geometry_, &colors_, o.body, o.facing == Facing::kRight ? kRight : kLeft,
                     motion->subject_height_m, &o.look);
  if (o.look.enabled)
    render_domain_background(geometry_, o, colors_, &background_);
  else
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
  if (o.look.enabled)
    configure_shadow(o.look.contact_shadow, o.look.shadow_softness);
  else
    configure_shadow(0.45, 1.0);
  blur_samples_ = 1;
  if (o.look.enabled) {
    shadow_canvas_ = cv::Mat::zeros(background_.size(), CV_8UC1);
    shadow_out_ = geometry_.distorted() ? cv::Mat::zeros(image, CV_8UC1) : shadow_canvas_;
    // The feet move up to ~10 m/s in the image: one pose per ~2 px of travel.
    const double travel_px = 10.0 * o.look.exposure_s * geometry_.ppm;
    blur_samples_ = std::clamp(static_cast<int>(std::ceil(travel_px / 2.0)), 1, 8);
    if (blur_samples_ > 1) {
      blur_acc_.create(background_.size(), CV_32FC3);
      blur_scratch_.create(background_.size(), CV_8UC3);
      blur_mask_.create(background_.size(), CV_8UC1);
    }
    flicker_phase_ = cv::RNG(o.seed * 31 + 7).uniform(0.0, 2 * M_PI);
  }
  shadow_dirty_ = cv::Rect();
  dirty_canvas_ = dirty_out_ = cv::Rect();
  return Status::ok();
}

void ClipRenderer::configure_shadow(double strength, double softness) {
  // Soft shadow below the runner: a blurred ellipse, as a keep-fraction map.
  const int sw = std::max(8, static_cast<int>(1.1 * geometry_.ppm));
  const int sh = std::max(4, static_cast<int>(0.14 * std::max(1.0, softness) * geometry_.ppm));
  cv::Mat alpha = cv::Mat::zeros(sh, sw, CV_32FC1);
  const int rows = std::max(4, static_cast<int>(0.14 * geometry_.ppm));
  cv::ellipse(alpha, cv::Point(sw / 2, sh / 2), cv::Size(sw * 3 / 8, std::max(1, rows / 4)), 0, 0,
              360, cv::Scalar(1.0), cv::FILLED, cv::LINE_AA);
  const int blur = (std::max(3, static_cast<int>(rows / 2 * softness)) | 1);
  cv::GaussianBlur(alpha, alpha, cv::Size(blur * 3 | 1, blur), 0);
  cv::Mat keep = 255.0 * (1.0 - strength * alpha);
  keep.convertTo(shadow_keep1_, CV_8UC1);
  cv::merge(std::vector<cv::Mat>{shadow_keep1_, shadow_keep1_, shadow_keep1_}, shadow_keep_);
}

cv::Rect ClipRenderer::apply_shadow(const PointSet& p) {
  const double x = 0.5 * (p[kRHip].x() + p[kLHip].x()) - 0.05;
  const cv::Point2d c = geometry_.to_canvas({x, 0.0});
  const cv::Rect r(cvRound(c.x) - shadow_keep_.cols / 2, cvRound(c.y) - shadow_keep_.rows / 2,
                   shadow_keep_.cols, shadow_keep_.rows);
  const cv::Rect shadow_rect = r & cv::Rect(0, 0, canvas_.cols, canvas_.rows);
  shadow_keep_rect_ = shadow_rect - r.tl();
  if (shadow_rect.area() > 0) {
    cv::Mat roi = canvas_(shadow_rect);
    cv::multiply(roi, shadow_keep_(shadow_keep_rect_), roi, 1.0 / 255.0);
  }
  return shadow_rect;
}

cv::Rect ClipRenderer::draw_blurred(double tau, const PointSet& centre, const cv::Rect& shadow) {
  const double exposure = options_.look.exposure_s;
  cv::Rect box = painter_.bounds(centre, canvas_.size()) | shadow;
  for (int j = 0; j < blur_samples_; ++j) {
    const double t = tau + exposure * (static_cast<double>(j) / (blur_samples_ - 1) - 0.5);
    box |= painter_.bounds(loop_->sample(t), canvas_.size());
  }
  cv::Mat acc = blur_acc_(box);
  acc.setTo(0);
  for (int j = 0; j < blur_samples_; ++j) {
    const double t = tau + exposure * (static_cast<double>(j) / (blur_samples_ - 1) - 0.5);
    background_(box).copyTo(canvas_(box));
    if (shadow.area() > 0) apply_shadow(centre);
    painter_.draw(loop_->sample(t), canvas_, blur_mask_);
    cv::accumulate(canvas_(box), acc);
  }
  acc.convertTo(canvas_(box), CV_8UC3, 1.0 / blur_samples_);
  painter_.draw(centre, blur_scratch_, mask_canvas_);  // the truth: mid-exposure
  return box;
}

void ClipRenderer::update_shadow_mask(const cv::Rect& shadow_rect) {
  if (shadow_dirty_.area() > 0) shadow_canvas_(shadow_dirty_).setTo(0);
  shadow_dirty_ = shadow_rect;
  if (shadow_rect.area() == 0) return;
  cv::Mat out = shadow_canvas_(shadow_rect), runner;
  cv::compare(shadow_keep1_(shadow_keep_rect_), 242, out, cv::CMP_LT);  // 5 % darker or more
  cv::compare(mask_canvas_(shadow_rect), 0, runner, cv::CMP_EQ);
  cv::bitwise_and(out, runner, out);
}

double ClipRenderer::gain_at(double t) const {
  double gain = 1.0;
  if (options_.drift_amplitude > 0) {
    const double w = 2 * M_PI * t / options_.drift_period_s;
    gain = 1.0 + options_.drift_amplitude * (0.8 * std::sin(w) + 0.2 * std::sin(2.7 * w + 1.0));
  }
  const DomainLook& l = options_.look;
  if (l.enabled && l.flicker_amplitude > 0) {
    // Mains flicker averaged over the exposure: sinc(pi f T) of its amplitude.
    const double x = M_PI * l.flicker_hz * l.exposure_s;
    const double average = x > 1e-9 ? std::sin(x) / x : 1.0;
    gain *= 1.0 +
            l.flicker_amplitude * average * std::sin(2 * M_PI * l.flicker_hz * t + flicker_phase_);
  }
  return gain;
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
    if (options_.look.enabled) shadow_out_(dirty_out_).setTo(0);
  }
  dirty_canvas_ = dirty_out_ = cv::Rect();
  truth->valid = i >= empty_frames_;
  cv::Rect shadow_rect;
  if (truth->valid) {
    truth->pose = loop_->sample(loop_time(i));
    truth->angles = compute_angles(truth->pose);
    const PointSet& p = truth->pose;
    if (options_.shadow) shadow_rect = apply_shadow(p);
    if (blur_samples_ > 1)
      dirty_canvas_ = draw_blurred(loop_time(i), p, shadow_rect);
    else
      dirty_canvas_ = painter_.draw(p, canvas_, mask_canvas_) | shadow_rect;
  }
  if (options_.look.enabled) update_shadow_mask(shadow_rect);
  if (truth->valid && geometry_.distorted()) {
    dirty_out_ = image_rect_of(dirty_canvas_);
    if (dirty_out_.area() > 0) {
      cv::Mat o = out_(dirty_out_), m = mask_out_(dirty_out_);
      cv::remap(canvas_, o, map_x_(dirty_out_), map_y_(dirty_out_), cv::INTER_LINEAR,
                cv::BORDER_REPLICATE);
      cv::remap(mask_canvas_, m, map_x_(dirty_out_), map_y_(dirty_out_), cv::INTER_NEAREST,
                cv::BORDER_CONSTANT, cv::Scalar(0));
      if (options_.look.enabled) {
        cv::Mat sh = shadow_out_(dirty_out_);
        cv::remap(shadow_canvas_, sh, map_x_(dirty_out_), map_y_(dirty_out_), cv::INTER_NEAREST,
                  cv::BORDER_CONSTANT, cv::Scalar(0));
      }
    }
  }
  const double gain = gain_at(i / options_.fps);
  const cv::Mat* shown = &out_;
  double shown_gain = gain;
  if (options_.look.enabled) {  // white balance and the camera's gain
    const DomainLook& l = options_.look;
    const double k = gain * l.gain;
    cv::multiply(out_,
                 cv::Scalar(k * l.white_balance[0], k * l.white_balance[1], k * l.white_balance[2]),
                 balanced_);
    shown = &balanced_;
    shown_gain = 1.0;
  }
  if (!noise_.empty()) {
    cv::RNG rng(options_.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(i) * 7919 + 1);
    const cv::Rect view(rng.uniform(0, 64), rng.uniform(0, 64), options_.width, options_.height);
    cv::addWeighted(*shown, shown_gain, noise_(view), 1.0, -128.0, frame_);
  } else {
    shown->convertTo(frame_, -1, shown_gain, 0.0);
  }
}

}  // namespace stridecam::synth
