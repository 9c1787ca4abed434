// The domain's backgrounds: a plain wall, or a cluttered gym (panels, posters,
// racks, windows, other treadmills' consoles), with some objects whose luma
// equals the runner's skin or clothing, and the treadmill in the clip's shades.
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "tests/synth/scene.hpp"

namespace stridecam::synth {
namespace {

double luma(const cv::Scalar& bgr) {  // BT.601
  return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2];
}

// A random hue with the luma of `target`.
cv::Scalar same_luma(const cv::Scalar& target, cv::RNG& rng) {
  cv::Scalar c(rng.uniform(20.0, 235.0), rng.uniform(20.0, 235.0), rng.uniform(20.0, 235.0));
  const double want = luma(target), have = std::max(1.0, luma(c));
  c *= want / have;
  for (int k = 0; k < 3; ++k)
    c[k] = std::clamp(c[k], 0.0, 255.0);
  return c;
}

cv::Scalar random_colour(cv::RNG& rng, double lo, double hi) {
  return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
}

void draw_gym(const SceneGeometry& g, const Colors& c, cv::RNG& rng, cv::Mat* out) {
  // Panels: vertical joints every 0.6-1.4 m, alternate shades.
  const double panel_w = rng.uniform(0.6, 1.4);
  for (double x = -6.0, k = 0; x < 6.0; x += panel_w, ++k)
    if (static_cast<int>(k) % 2)
      fill_world_rect(*out, g, x, -0.24, x + panel_w, 4.0, c.wall * rng.uniform(0.85, 1.1));
  // Windows: bright, with mullions.
  const int windows = rng.uniform(0, 3);
  for (int i = 0; i < windows; ++i) {
    const double x = rng.uniform(-4.0, 3.0), y = rng.uniform(1.0, 1.6);
    const double ww = rng.uniform(0.8, 1.8), wh = rng.uniform(0.6, 1.2);
    fill_world_rect(*out, g, x, y, x + ww, y + wh, random_colour(rng, 200, 250));
    fill_world_rect(*out, g, x + 0.5 * ww - 0.02, y, x + 0.5 * ww + 0.02, y + wh, c.wall * 0.6);
  }
  // Posters, some with the luma of the runner's skin, shirt or shorts.
  const cv::Scalar targets[] = {c.skin, c.shirt, c.shorts};
  const int posters = rng.uniform(2, 6);
  for (int i = 0; i < posters; ++i) {
    const double x = rng.uniform(-4.0, 3.5), y = rng.uniform(0.4, 1.9);
    const double pw = rng.uniform(0.3, 0.9), ph = rng.uniform(0.3, 1.0);
    const cv::Scalar col = rng.uniform(0, 2) ? same_luma(targets[rng.uniform(0, 3)], rng)
                                             : random_colour(rng, 20, 240);
    fill_world_rect(*out, g, x, y, x + pw, y + ph, col);
    fill_world_rect(*out, g, x + 0.1 * pw, y + 0.55 * ph, x + 0.9 * pw, y + 0.85 * ph,
                    random_colour(rng, 20, 240));
  }
  // A rack of weights: uprights, shelves, discs.
  if (rng.uniform(0, 3)) {
    const double x = rng.uniform(-4.0, 2.5), rw = rng.uniform(0.8, 1.6);
    const cv::Scalar frame = random_colour(rng, 20, 120);
    fill_world_rect(*out, g, x, -0.24, x + 0.05, 1.3, frame);
    fill_world_rect(*out, g, x + rw - 0.05, -0.24, x + rw, 1.3, frame);
    for (double y = 0.2; y < 1.3; y += 0.4) {
      fill_world_rect(*out, g, x, y, x + rw, y + 0.04, frame);
      const cv::Scalar disc = same_luma(targets[rng.uniform(0, 3)], rng);
      for (double d = x + 0.12; d < x + rw - 0.1; d += 0.22) {
        const cv::Point2d p = g.to_canvas({d, y + 0.13});
        cv::circle(*out, p, std::max(2, static_cast<int>(0.09 * g.ppm)), disc, cv::FILLED,
                   cv::LINE_AA);
      }
    }
  }
  // Other treadmills' consoles behind this one, lower and smaller.
  const int consoles = rng.uniform(0, 3);
  for (int i = 0; i < consoles; ++i) {
    const double x = rng.uniform(-4.0, 3.0);
    const cv::Scalar body = random_colour(rng, 25, 90);
    cv::fillConvexPoly(
        *out, world_polygon_px(g, {{x, -0.1}, {x + 0.05, -0.1}, {x - 0.2, 0.8}, {x - 0.25, 0.8}}),
        body, cv::LINE_AA, 4);
    fill_world_rect(*out, g, x - 0.45, 0.8, x - 0.05, 1.0, body * 1.2);
    fill_world_rect(*out, g, x - 0.4, 0.84, x - 0.15, 0.95, random_colour(rng, 60, 200));
  }
}

}  // namespace

void render_domain_background(const SceneGeometry& g, const ClipOptions& o, const Colors& c,
                              cv::Mat* out) {
  const DomainLook& l = o.look;
  cv::RNG rng(o.seed * 6151 + 29);
  out->create(g.canvas_height(), g.canvas_width(), CV_8UC3);
  out->setTo(c.wall);
  fill_world_rect(*out, g, -30, -10, 30, -0.24, c.floor);  // a quad: it tilts with the camera
  fill_world_rect(*out, g, -30, -0.24, 30, -0.14, c.wall * rng.uniform(0.6, 0.9));  // skirting
  if (l.scene == SceneKind::kGym) {
    draw_gym(g, c, rng, out);
  } else if (rng.uniform(0, 2)) {
    const double door_x = rng.uniform(-3.5, -1.8);
    fill_world_rect(*out, g, door_x, -0.24, door_x + 0.95, 2.1, c.wall * 0.88);
    fill_world_rect(*out, g, door_x + 0.06, -0.14, door_x + 0.89, 2.04, c.wall * 0.95);
  }
  add_texture(out, rng, rng.uniform(1.0, 8.0), rng.uniform(1.0, 7.0), rng.uniform(8, 40));
  draw_treadmill(g, c, out);
}

}  // namespace stridecam::synth
