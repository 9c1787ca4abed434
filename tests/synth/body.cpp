#include "tests/synth/body.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace stridecam::synth {
namespace {

Eigen::Vector2d lerp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t) {
  return a + t * (b - a);
}
Eigen::Vector2d perp(const Eigen::Vector2d& d) {
  return {-d.y(), d.x()};
}

}  // namespace

void BodyPainter::configure(const SceneGeometry* geometry, const Colors* colors, BodyStyle style,
                            Side near_side, double subject_height_m, const DomainLook* look) {
  g_ = geometry;
  c_ = colors;
  style_ = style;
  near_ = near_side;
  s_ = subject_height_m / 1.81;
  if (look && look->enabled) {
    limb_w_ = look->limb_width;
    torso_w_ = look->torso_width;
    far_shade_ = look->far_shade;
    tights_ = look->legs == LegWear::kTights;
    shorts_len_ = look->legs == LegWear::kShortShorts ? 0.42
                  : look->legs == LegWear::kTights    ? 1.0
                                                      : 0.72;
    if (look->legs == LegWear::kLooseShorts) shorts_hip_r_ = 0.115, shorts_knee_r_ = 0.1;
    if (tights_) shorts_hip_r_ = 0.088, shorts_knee_r_ = 0.058;
    sleeve_len_ = look->top == TopWear::kShortSleeves  ? 0.38
                  : look->top == TopWear::kLongSleeves ? 2.0
                                                       : 0.0;
    bald_ = look->hair == HairStyle::kBald;
    long_hair_ = look->hair == HairStyle::kLong;
  }
  poly_.reserve(64);
  px_.reserve(64);
}

void BodyPainter::fill(const cv::Scalar& color) {
  px_.clear();
  for (const auto& p : poly_) {
    const cv::Point2d c = far_pass_ ? g_->to_canvas_far(p) : g_->to_canvas(p);
    px_.emplace_back(cvRound(c.x * 16), cvRound(c.y * 16));
  }
  cv::fillConvexPoly(*canvas_, px_, color, cv::LINE_AA, 4);
  cv::fillConvexPoly(*mask_, px_, cv::Scalar(255), cv::LINE_8, 4);
}

void BodyPainter::capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double ra, double rb,
                          const cv::Scalar& color) {
  const double len = (b - a).norm();
  const Eigen::Vector2d d = len > 1e-9 ? Eigen::Vector2d((b - a) / len) : Eigen::Vector2d(0, -1);
  const Eigen::Vector2d n = perp(d);
  poly_.clear();
  constexpr int kArc = 8;
  for (int k = 0; k <= kArc; ++k) {  // back half-circle at a, then front at b
    const double t = M_PI / 2 + M_PI * k / kArc;
    poly_.push_back(a + ra * s_ * (std::cos(t) * d + std::sin(t) * n));
  }
  for (int k = 0; k <= kArc; ++k) {
    const double t = -M_PI / 2 + M_PI * k / kArc;
    poly_.push_back(b + rb * s_ * (std::cos(t) * d + std::sin(t) * n));
  }
  fill(color);
}

void BodyPainter::ellipse(const Eigen::Vector2d& c, const Eigen::Vector2d& up, double half_fwd,
                          double half_up, const cv::Scalar& color) {
  const Eigen::Vector2d u = up.normalized(), f(u.y(), -u.x());
  poly_.clear();
  for (int k = 0; k < 20; ++k) {
    const double t = 2 * M_PI * k / 20;
    poly_.push_back(c + s_ * (half_fwd * std::cos(t) * f + half_up * std::sin(t) * u));
  }
  fill(color);
}

void BodyPainter::outline(std::initializer_list<Eigen::Vector2d> pts, const cv::Scalar& color) {
  poly_.assign(pts.begin(), pts.end());
  fill(color);
}

void BodyPainter::leg(const PointSet& p, Side s, double shade) {
  const Eigen::Vector2d hip = p[leg_point(s, kHipOff)], knee = p[leg_point(s, kKneeOff)];
  const Eigen::Vector2d ankle = p[leg_point(s, kAnkleOff)];
  const Eigen::Vector2d heel = p[leg_point(s, kHeelOff)], toe = p[leg_point(s, kToeOff)];
  if (style_ == BodyStyle::kSimple) {
    capsule(hip, knee, 0.07, 0.07, c_->shorts * shade);
    capsule(knee, ankle, 0.05, 0.05, c_->skin * shade);
    capsule(heel, toe, 0.03, 0.03, c_->shoe * shade);
    return;
  }
  const double w = limb_w_;
  const cv::Scalar shank_colour = tights_ ? c_->shorts : c_->skin;
  capsule(hip, knee, 0.085 * w, 0.056 * w, c_->skin * shade);
  capsule(lerp(knee, ankle, 0.3), ankle, 0.058 * w, 0.033 * w, shank_colour * shade);  // calf
  capsule(knee, lerp(knee, ankle, 0.3), 0.052 * w, 0.058 * w, shank_colour * shade);
  capsule(hip, lerp(hip, knee, shorts_len_), shorts_hip_r_ * w, shorts_knee_r_ * w,
          c_->shorts * shade);  // shorts leg
  // Shoe in the sole frame: sole line heel -> toe, `n` pointing out of the sole.
  const double len = (toe - heel).norm();
  const Eigen::Vector2d d = (toe - heel) / std::max(len, 1e-9), n = perp(d);
  const auto at = [&](double along, double up) {
    return Eigen::Vector2d(heel + along * len * d + up * s_ * n);
  };
  outline({at(-0.02, 0.0), at(1.0, 0.0), at(1.0, 0.03), at(0.72, 0.06), at(0.4, 0.085),
           at(0.12, 0.1), at(-0.03, 0.07)},
          c_->shoe * shade);
  outline({at(-0.02, 0.0), at(1.0, 0.0), at(0.98, 0.016), at(-0.02, 0.02)}, c_->sole * shade);
}

void BodyPainter::arm(const PointSet& p, Side s, double shade) {
  const int b = s == kRight ? kRShoulder : kLShoulder;
  const Eigen::Vector2d sh = p[b], el = p[b + 1], wr = p[b + 2];
  const double w = limb_w_;
  capsule(sh, el, 0.045 * w, 0.037 * w, c_->skin * shade);
  if (sleeve_len_ > 0.0)
    capsule(sh, lerp(sh, el, std::min(sleeve_len_, 1.0)), 0.052 * w, 0.047 * w,
            c_->shirt * shade);  // sleeve
  capsule(el, wr, 0.036 * w, 0.027 * w, (sleeve_len_ > 1.0 ? c_->shirt : c_->skin) * shade);
  const Eigen::Vector2d d = (wr - el).normalized();
  ellipse(wr + 0.04 * s_ * d, perp(d), 0.045, 0.032, c_->skin * shade);
}

void BodyPainter::torso(const PointSet& p) {
  const Eigen::Vector2d hip = 0.5 * (p[kRHip] + p[kLHip]);
  const Eigen::Vector2d axis = p[kNeck] - hip;
  const double len = axis.norm();
  const Eigen::Vector2d u = axis / std::max(len, 1e-9), f(u.y(), -u.x());
  const double k = len / 0.54;  // profile in metres of a 0.54 m trunk
  const auto at = [&](double fw, double up) {
    return Eigen::Vector2d(hip + s_ * torso_w_ * fw * f + k * up * u);
  };
  if (style_ == BodyStyle::kSimple) {
    capsule(hip, p[kNeck], 0.12, 0.12, c_->shirt);
    ellipse(p[kHead], p[kHead] - p[kNeck], 0.1, 0.1, c_->skin);
    return;
  }
  // Back is convex in pieces: chest, abdomen, pelvis with buttocks.
  outline({at(0.1, 0.3), at(0.115, 0.42), at(0.07, 0.51), at(-0.04, 0.53), at(-0.105, 0.44),
           at(-0.09, 0.3)},
          c_->shirt);
  outline({at(0.1, 0.08), at(0.12, 0.2), at(0.11, 0.34), at(-0.09, 0.34), at(-0.08, 0.18),
           at(-0.1, 0.08)},
          c_->shirt);
  outline({at(0.095, -0.07), at(0.11, 0.12), at(-0.1, 0.12), at(-0.135, 0.03), at(-0.11, -0.07),
           at(0.0, -0.1)},
          c_->shorts);
  const Eigen::Vector2d head_up = p[kHead] - p[kNeck];
  capsule(p[kNeck] - 0.02 * u, lerp(p[kNeck], p[kHead], 0.5), 0.05, 0.048, c_->skin);
  const Eigen::Vector2d hu = head_up.normalized(), hf(hu.y(), -hu.x());
  if (long_hair_)  // down the back of the neck
    capsule(p[kHead] - s_ * 0.06 * hf, p[kNeck] - s_ * (0.07 * hf + 0.06 * hu), 0.07, 0.045,
            c_->hair);
  if (!bald_) ellipse(p[kHead] + s_ * (0.012 * hu - 0.012 * hf), head_up, 0.1, 0.118, c_->hair);
  ellipse(p[kHead] + s_ * (0.018 * hf - 0.014 * hu), head_up, 0.088, 0.1, c_->skin);
}

cv::Rect BodyPainter::draw(const PointSet& p, cv::Mat& canvas, cv::Mat& mask) {
  canvas_ = &canvas;
  mask_ = &mask;
  const Side far = near_ == kRight ? kLeft : kRight;
  const double far_shade = far_shade_;
  far_pass_ = true;
  if (style_ == BodyStyle::kFull) arm(p, far, far_shade);
  leg(p, far, style_ == BodyStyle::kFull ? far_shade : 1.0);
  far_pass_ = false;
  torso(p);
  leg(p, near_, 1.0);
  if (style_ == BodyStyle::kFull) arm(p, near_, 1.0);
  return bounds(p, canvas.size());
}

cv::Rect BodyPainter::bounds(const PointSet& p, const cv::Size& canvas) const {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const auto& q : p) {
    for (const cv::Point2d& c : {g_->to_canvas(q), g_->to_canvas_far(q)})
      x0 = std::min(x0, c.x), x1 = std::max(x1, c.x), y0 = std::min(y0, c.y),
      y1 = std::max(y1, c.y);
  }
  const double pad = 0.2 * s_ * std::max(1.0, std::max(limb_w_, torso_w_)) * g_->ppm + 3;
  const cv::Rect r(cvFloor(x0 - pad), cvFloor(y0 - pad), cvCeil(x1 - x0 + 2 * pad),
                   cvCeil(y1 - y0 + 2 * pad));
  return r & cv::Rect(0, 0, canvas.width, canvas.height);
}

}  // namespace stridecam::synth
