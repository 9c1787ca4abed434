// Scene geometry (camera, treadmill placement, lens distortion) and the
// static background: a textured wall and floor, the treadmill deck and console.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "tests/synth/generator.hpp"

namespace stridecam::synth {

struct Colors {
  cv::Scalar wall, floor, belt, deck, console, screen;
  cv::Scalar shirt, shorts, skin, hair, shoe, sole;
};
Colors palette_colors(Palette p);
// A domain clip's colours (options.look); the treadmill's console stays.
Colors look_colors(const DomainLook& look);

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
  // Domain clips only: camera roll about the image centre, and the far-side
  // limbs' perspective (scaled towards the image centre).
  bool tilted = false;
  double tilt_cos = 1.0, tilt_sin = 0.0;
  double far_scale = 1.0;

  void configure(const ClipOptions& o, double subject_height_m);
  int canvas_width() const { return width + 2 * margin_x; }
  int canvas_height() const { return height + 2 * margin_y; }
  bool distorted() const { return k1 != 0.0 || k2 != 0.0; }
  cv::Point2d to_canvas(const Eigen::Vector2d& w) const {
    const cv::Point2d p(origin_x_px + margin_x + sign * ppm * w.x(),
                        belt_y_px + margin_y - ppm * w.y());
    if (!tilted) return p;
    const double dx = p.x - cx - margin_x, dy = p.y - cy - margin_y;
    return {cx + margin_x + tilt_cos * dx - tilt_sin * dy,
            cy + margin_y + tilt_sin * dx + tilt_cos * dy};
  }
  // A far-side limb's point: further from the camera, so nearer the centre.
  cv::Point2d to_canvas_far(const Eigen::Vector2d& w) const {
    const cv::Point2d p = to_canvas(w);
    if (far_scale == 1.0) return p;
    const cv::Point2d c(cx + margin_x, cy + margin_y);
    return c + far_scale * (p - c);
  }
  // Canvas pixel -> image pixel (forward radial model).
  cv::Point2d canvas_to_image(const cv::Point2d& c) const;
  cv::Point2d to_image(const Eigen::Vector2d& w) const { return canvas_to_image(to_canvas(w)); }
  cv::Point2d to_image_far(const Eigen::Vector2d& w) const {
    return canvas_to_image(to_canvas_far(w));
  }
  // For every image pixel, the canvas pixel it shows (maps for cv::remap).
  void build_maps(cv::Mat* map_x, cv::Mat* map_y) const;
};

// Runner-frame polygons in canvas pixels (4 fractional bits, for fillConvexPoly
// with shift 4), and an axis-aligned world rectangle filled anti-aliased.
std::vector<cv::Point> world_polygon_px(const SceneGeometry& g,
                                        std::initializer_list<Eigen::Vector2d> pts);
void fill_world_rect(cv::Mat& img, const SceneGeometry& g, double x0, double y0, double x1,
                     double y1, const cv::Scalar& c);

// Adds low-frequency blotches (sigma low_sigma, cells of cell_px) and fine
// grain (sigma fine_sigma) to a BGR image, so a wall is not flat.
void add_texture(cv::Mat* out, cv::RNG& rng, double low_sigma, double fine_sigma, int cell_px);

// Renders the static background into a canvas-sized BGR image.
void render_background(const SceneGeometry& g, const ClipOptions& o, const Colors& c, cv::Mat* out);
// The treadmill: deck rail, belt, motor hood, uprights, console.
void draw_treadmill(const SceneGeometry& g, const Colors& c, cv::Mat* out);
// The domain's backgrounds (scene_domain.cpp): a plain or a cluttered gym
// wall, drawn from options.seed.
void render_domain_background(const SceneGeometry& g, const ClipOptions& o, const Colors& c,
                              cv::Mat* out);

}  // namespace stridecam::synth
