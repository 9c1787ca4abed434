// The rendered runner. Deliberately not the tracker's eight-segment model:
// tapered limbs with a calf, shoes, a shaped torso, neck, head with hair,
// arms; the far-side limbs drawn darker, behind the trunk.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "tests/synth/motion.hpp"
#include "tests/synth/scene.hpp"

namespace stridecam::synth {

class BodyPainter {
 public:
  // `look` (optional) varies widths, clothing, hair and the far-side shade.
  void configure(const SceneGeometry* geometry, const Colors* colors, BodyStyle style,
                 Side near_side, double subject_height_m, const DomainLook* look = nullptr);
  // The canvas rectangle a pose may touch (what draw() returns).
  cv::Rect bounds(const PointSet& pose, const cv::Size& canvas) const;
  // Draws the body into the canvas (anti-aliased) and the mask (255 = body);
  // returns the canvas rectangle it may have touched.
  cv::Rect draw(const PointSet& pose, cv::Mat& canvas, cv::Mat& mask);

 private:
  void fill(const cv::Scalar& color);  // fills poly_ on both targets
  void capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double ra, double rb,
               const cv::Scalar& color);
  void ellipse(const Eigen::Vector2d& c, const Eigen::Vector2d& up, double half_fwd, double half_up,
               const cv::Scalar& color);
  void outline(std::initializer_list<Eigen::Vector2d> pts, const cv::Scalar& color);
  void leg(const PointSet& p, Side s, double shade);
  void arm(const PointSet& p, Side s, double shade);
  void torso(const PointSet& p);

  const SceneGeometry* g_ = nullptr;
  const Colors* c_ = nullptr;
  BodyStyle style_ = BodyStyle::kFull;
  Side near_ = kRight;
  double s_ = 1.0;  // body scale: subject height / 1.81 m
  double limb_w_ = 1.0, torso_w_ = 1.0, far_shade_ = 0.68;
  double shorts_len_ = 0.42, shorts_hip_r_ = 0.094, shorts_knee_r_ = 0.075;
  double sleeve_len_ = 0.38;  // of the upper arm; > 1 covers the forearm too
  bool tights_ = false, bald_ = false, long_hair_ = false;
  bool far_pass_ = false;  // drawing a far-side limb (perspective)
  cv::Mat* canvas_ = nullptr;
  cv::Mat* mask_ = nullptr;
  std::vector<Eigen::Vector2d> poly_;  // reused: no allocation per part
  std::vector<cv::Point> px_;
};

}  // namespace stridecam::synth
