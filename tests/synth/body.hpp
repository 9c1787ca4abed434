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
  void configure(const SceneGeometry* geometry, const Colors* colors, BodyStyle style,
                 Side near_side, double subject_height_m);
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
  cv::Mat* canvas_ = nullptr;
  cv::Mat* mask_ = nullptr;
  std::vector<Eigen::Vector2d> poly_;  // reused: no allocation per part
  std::vector<cv::Point> px_;
};

}  // namespace stridecam::synth
