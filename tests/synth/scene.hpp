// Scene geometry (camera, treadmill placement, lens distortion) and the
// static background: a textured wall and floor, the treadmill deck and console.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "tests/synth/generator.hpp"

namespace stridecam::synth {

struct Colors {
  cv::Scalar wall, floor, belt, deck, console, screen;
  cv::Scalar shirt, shorts, skin, hair, shoe, sole;
};
Colors palette_colors(Palette p);

// Runner-frame metres -> canvas pixels -> (distorted) image pixels. The canvas
// is the undistorted render target: the image plus margins wide enough that
// barrel distortion never pulls pixels from outside it.
struct SceneGeometry {
  int width = 0, height = 0;       // output image
  int margin_x = 0, margin_y = 0;  // canvas = image + 2 * margin
  double ppm = 0.0;                // pixels per metre at the running plane
  double origin_x_px = 0.0;        // image x of runner X = 0 (undistorted)
  double belt_y_px = 0.0;          // image y of the belt surface (undistorted)
  double sign = 1.0;               // +1 facing right, -1 facing left
  double k1 = 0.0, k2 = 0.0, f_px = 0.0, cx = 0.0, cy = 0.0;

  void configure(const ClipOptions& o, double subject_height_m);
  int canvas_width() const { return width + 2 * margin_x; }
  int canvas_height() const { return height + 2 * margin_y; }
  bool distorted() const { return k1 != 0.0 || k2 != 0.0; }
  cv::Point2d to_canvas(const Eigen::Vector2d& w) const {
    return {origin_x_px + margin_x + sign * ppm * w.x(), belt_y_px + margin_y - ppm * w.y()};
  }
  // Canvas pixel -> image pixel (forward radial model).
  cv::Point2d canvas_to_image(const cv::Point2d& c) const;
  cv::Point2d to_image(const Eigen::Vector2d& w) const { return canvas_to_image(to_canvas(w)); }
  // For every image pixel, the canvas pixel it shows (maps for cv::remap).
  void build_maps(cv::Mat* map_x, cv::Mat* map_y) const;
};

// Renders the static background into a canvas-sized BGR image.
void render_background(const SceneGeometry& g, const ClipOptions& o, const Colors& c, cv::Mat* out);

}  // namespace stridecam::synth
