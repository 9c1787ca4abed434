#include "tests/synth/scene.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace stridecam::synth {

Colors palette_colors(Palette p) {  // BGR
  Colors c;
  c.belt = {42, 42, 46};
  c.deck = {72, 74, 78};
  c.console = {48, 48, 54};
  c.screen = {150, 120, 40};
  c.sole = {60, 60, 64};
  if (p == Palette::kLowContrast) {
    // Clothing close to what is behind it: grey shirt on a grey wall, dark
    // shorts and shoes against the dark deck.
    c.wall = {150, 152, 155};
    c.floor = {104, 106, 110};
    c.shirt = {142, 148, 152};
    c.shorts = {62, 62, 64};
    c.skin = {128, 142, 162};
    c.hair = {70, 72, 78};
    c.shoe = {88, 90, 94};
  } else {
    c.wall = {196, 204, 210};
    c.floor = {112, 120, 130};
    c.shirt = {50, 50, 190};
    c.shorts = {70, 40, 25};
    c.skin = {120, 155, 205};
    c.hair = {30, 32, 40};
    c.shoe = {225, 225, 228};
  }
  return c;
}

Colors look_colors(const DomainLook& l) {
  Colors c = palette_colors(Palette::kNormal);
  const auto bgr = [](const Bgr& v) { return cv::Scalar(v[0], v[1], v[2]); };
  c.wall = bgr(l.wall);
  c.floor = bgr(l.floor);
  c.deck = bgr(l.deck);
  c.belt = bgr(l.belt);
  c.shirt = bgr(l.shirt);
  c.shorts = bgr(l.shorts);
  c.skin = bgr(l.skin);
  c.hair = bgr(l.hair_color);
  c.shoe = bgr(l.shoe);
  c.sole = c.shoe * 0.45 + cv::Scalar(30, 30, 30);
  return c;
}

void SceneGeometry::configure(const ClipOptions& o, double subject_height_m) {
  width = o.width;
  height = o.height;
  ppm = o.runner_scale * height / subject_height_m;
  sign = o.facing == Facing::kRight ? 1.0 : -1.0;
  belt_y_px = 0.84 * height;
  // Centre the treadmill (deck from 1.0 m behind to 1.45 m ahead of the hips).
  origin_x_px = 0.5 * width - sign * 0.22 * ppm;
  if (o.look.enabled) {
    belt_y_px = o.look.belt_y_fraction * height;
    origin_x_px += o.look.offset_x_fraction * width;
    tilted = o.look.tilt_deg != 0.0;
    tilt_cos = std::cos(o.look.tilt_deg * M_PI / 180.0);
    tilt_sin = std::sin(o.look.tilt_deg * M_PI / 180.0);
    if (o.look.far_depth_m > 0.0 && o.look.camera_distance_m > 0.0)
      far_scale = o.look.camera_distance_m / (o.look.camera_distance_m + o.look.far_depth_m);
  }
  k1 = o.k1;
  k2 = o.k2;
  f_px = 0.5 * width;
  cx = 0.5 * width;
  cy = 0.5 * height;
  margin_x = margin_y = 0;
  if (!distorted()) return;
  // Undistorted radius of the image corner, by Newton on r(1 + k1 r^2 + k2 r^4).
  const double rd = std::hypot(cx, cy) / f_px;
  double ru = rd;
  for (int i = 0; i < 30; ++i) {
    const double r2 = ru * ru;
    const double g = ru * (1 + k1 * r2 + k2 * r2 * r2) - rd;
    const double dg = 1 + 3 * k1 * r2 + 5 * k2 * r2 * r2;
    ru -= g / std::max(dg, 0.1);
  }
  const double s = std::clamp(ru / rd, 1.0, 2.0);
  margin_x = static_cast<int>(std::ceil((s - 1.0) * cx)) + 2;
  margin_y = static_cast<int>(std::ceil((s - 1.0) * cy)) + 2;
}

cv::Point2d SceneGeometry::canvas_to_image(const cv::Point2d& c) const {
  if (!distorted()) return c;
  const double xu = (c.x - margin_x - cx) / f_px, yu = (c.y - margin_y - cy) / f_px;
  const double r2 = xu * xu + yu * yu;
  const double k = 1 + k1 * r2 + k2 * r2 * r2;
  return {cx + f_px * xu * k, cy + f_px * yu * k};
}

void SceneGeometry::build_maps(cv::Mat* map_x, cv::Mat* map_y) const {
  map_x->create(height, width, CV_32FC1);
  map_y->create(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v) {
    float* mx = map_x->ptr<float>(v);
    float* my = map_y->ptr<float>(v);
    for (int u = 0; u < width; ++u) {
      const double xd = (u - cx) / f_px, yd = (v - cy) / f_px;
      const double rd = std::hypot(xd, yd);
      double ru = rd;
      for (int i = 0; i < 8 && rd > 0; ++i) {
        const double r2 = ru * ru;
        const double g = ru * (1 + k1 * r2 + k2 * r2 * r2) - rd;
        ru -= g / std::max(1 + 3 * k1 * r2 + 5 * k2 * r2 * r2, 0.1);
      }
      const double s = rd > 0 ? ru / rd : 1.0;
      mx[u] = static_cast<float>(cx + margin_x + f_px * xd * s);
      my[u] = static_cast<float>(cy + margin_y + f_px * yd * s);
    }
  }
}

std::vector<cv::Point> world_polygon_px(const SceneGeometry& g,
                                        std::initializer_list<Eigen::Vector2d> pts) {
  std::vector<cv::Point> out;
  for (const auto& p : pts) {
    const cv::Point2d c = g.to_canvas(p);
    out.emplace_back(cvRound(c.x * 16), cvRound(c.y * 16));
  }
  return out;
}

void fill_world_rect(cv::Mat& img, const SceneGeometry& g, double x0, double y0, double x1,
                     double y1, const cv::Scalar& c) {
  const auto p = world_polygon_px(g, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  cv::fillConvexPoly(img, p, c, cv::LINE_AA, 4);
}

void add_texture(cv::Mat* out, cv::RNG& rng, double low_sigma, double fine_sigma, int cell_px) {
  const int w = out->cols, h = out->rows;
  cv::Mat low(h / cell_px + 2, w / cell_px + 2, CV_32FC1), fine(h, w, CV_32FC1), tex;
  rng.fill(low, cv::RNG::NORMAL, 0.0, low_sigma);
  cv::resize(low, tex, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  rng.fill(fine, cv::RNG::NORMAL, 0.0, fine_sigma);
  cv::GaussianBlur(fine, fine, cv::Size(3, 3), 0.8);
  tex += fine;
  cv::Mat tex3, base;
  cv::merge(std::vector<cv::Mat>{tex, tex, tex}, tex3);
  out->convertTo(base, CV_32FC3);
  base += tex3;
  base.convertTo(*out, CV_8UC3);
}

void render_background(const SceneGeometry& g, const ClipOptions& o, const Colors& c,
                       cv::Mat* out) {
  const int w = g.canvas_width(), h = g.canvas_height();
  cv::RNG rng(o.seed * 7919 + 17);
  out->create(h, w, CV_8UC3);
  const int floor_y = static_cast<int>(g.to_canvas({0.0, -0.24}).y);
  out->rowRange(0, std::clamp(floor_y, 0, h)).setTo(c.wall);
  out->rowRange(std::clamp(floor_y, 0, h), h).setTo(c.floor);
  if (o.textured_background) {
    const double m = g.ppm;
    // Wall furniture: skirting board, a door frame, a poster, panel joints.
    const double door_x = rng.uniform(-3.5, -1.8), poster_x = rng.uniform(1.6, 2.6);
    fill_world_rect(*out, g, -20, -0.24, 20, -0.14, c.wall * 0.8);
    fill_world_rect(*out, g, door_x, -0.24, door_x + 0.95, 2.1, c.wall * 0.88);
    fill_world_rect(*out, g, door_x + 0.06, -0.14, door_x + 0.89, 2.04, c.wall * 0.95);
    fill_world_rect(*out, g, poster_x, 1.05, poster_x + 0.6, 1.85, cv::Scalar(80, 140, 170));
    fill_world_rect(*out, g, poster_x + 0.05, 1.1, poster_x + 0.55, 1.45, cv::Scalar(160, 110, 60));
    for (double y = 0.6; y < 4.0; y += 1.2)
      fill_world_rect(*out, g, -20, y, 20, y + 0.012, c.wall * 0.9);
    // Low-frequency blotches plus fine grain, so the wall is not flat.
    add_texture(out, rng, 5.0, 5.0, 24);
    (void)m;
  }
  draw_treadmill(g, c, out);
}

void draw_treadmill(const SceneGeometry& g, const Colors& c, cv::Mat* out) {
  // Treadmill: deck rail, belt, motor hood, uprights, console (front = ahead).
  fill_world_rect(*out, g, -1.02, -0.24, -0.94, -0.2, c.deck * 0.6);
  fill_world_rect(*out, g, 1.3, -0.24, 1.38, -0.2, c.deck * 0.6);
  fill_world_rect(*out, g, -1.0, -0.2, 1.1, -0.02, c.deck);
  fill_world_rect(*out, g, -1.0, -0.02, 1.1, 0.028, c.belt);
  fill_world_rect(*out, g, -1.0, -0.12, 1.1, -0.1, c.deck * 1.25);
  cv::fillConvexPoly(
      *out,
      world_polygon_px(g, {{1.05, -0.22}, {1.48, -0.22}, {1.5, 0.05}, {1.4, 0.14}, {1.05, 0.12}}),
      c.deck * 0.85, cv::LINE_AA, 4);
  cv::fillConvexPoly(*out,
                     world_polygon_px(g, {{1.32, 0.1}, {1.39, 0.1}, {1.1, 1.18}, {1.04, 1.18}}),
                     c.console, cv::LINE_AA, 4);
  cv::fillConvexPoly(*out,
                     world_polygon_px(g, {{0.55, 1.0}, {1.08, 1.03}, {1.08, 1.065}, {0.55, 1.035}}),
                     c.console * 1.2, cv::LINE_AA, 4);
  cv::fillConvexPoly(*out,
                     world_polygon_px(g, {{0.86, 1.12}, {1.2, 1.08}, {1.26, 1.36}, {0.94, 1.42}}),
                     c.console, cv::LINE_AA, 4);
  cv::fillConvexPoly(*out,
                     world_polygon_px(g, {{0.93, 1.18}, {1.16, 1.15}, {1.2, 1.31}, {0.98, 1.35}}),
                     c.screen, cv::LINE_AA, 4);
}

}  // namespace stridecam::synth
