#include "app/analyze/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stridecam {
namespace {

constexpr double kWidth = 520, kHeight = 230;
constexpr double kPadLeft = 48, kPadRight = 12, kPadTop = 28, kPadBottom = 36;
const char* const kColour[2] = {"#c0392b", "#2062b0"};  // right red, left blue

struct Frame {
  double y_min, y_max;
  double x(double percent) const {
    return kPadLeft + (kWidth - kPadLeft - kPadRight) * percent / 100;
  }
  double y(double v) const {
    return kPadTop + (kHeight - kPadTop - kPadBottom) * (y_max - v) / (y_max - y_min);
  }
};

std::string fmt(const char* f, double a, double b = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

std::string cycle_plot_svg(const std::string& title, const CycleCurve& right,
                           const CycleCurve& left, double toe_off_right_percent,
                           double toe_off_left_percent) {
  const CycleCurve* curves[2] = {&right, &left};
  double lo = INFINITY, hi = -INFINITY;
  for (const CycleCurve* c : curves) {
    if (c->strides == 0) continue;
    for (int p = 0; p < kCyclePoints; ++p) {
      lo = std::min(lo, c->mean[p] - c->sd[p]);
      hi = std::max(hi, c->mean[p] + c->sd[p]);
    }
  }
  if (!(hi > lo)) {
    lo = -10;
    hi = 10;
  }
  // Round the axis out to a tick step of 5, 10 or 20 degrees.
  const double step = (hi - lo) > 120 ? 40 : (hi - lo) > 60 ? 20 : (hi - lo) > 25 ? 10 : 5;
  const Frame fr{std::floor(lo / step) * step, std::ceil(hi / step) * step};
  std::string s =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"520\" "
      "height=\"230\" viewBox=\"0 0 520 230\" role=\"img\">\n";
  s += "<title>" + title + "</title>\n";
  s += "<text x=\"" + fmt("%.0f", kPadLeft) + "\" y=\"18\" class=\"pt\">" + title + "</text>\n";
  for (double v = fr.y_min; v <= fr.y_max + 1e-9; v += step) {
    s += "<line x1=\"" + fmt("%.1f", fr.x(0)) + "\" x2=\"" + fmt("%.1f", fr.x(100)) + "\" y1=\"" +
         fmt("%.1f", fr.y(v)) + "\" y2=\"" + fmt("%.1f", fr.y(v)) + "\" class=\"grid\"/>\n";
    s += "<text x=\"" + fmt("%.0f", kPadLeft - 6) + "\" y=\"" + fmt("%.1f", fr.y(v) + 4) +
         "\" class=\"yl\">" + fmt("%.0f", v) + "</text>\n";
  }
  for (int p = 0; p <= 100; p += 20) {
    s += "<text x=\"" + fmt("%.1f", fr.x(p)) + "\" y=\"" + fmt("%.0f", kHeight - kPadBottom + 16) +
         "\" class=\"xl\">" + std::to_string(p) + "</text>\n";
  }
  s += "<text x=\"" + fmt("%.1f", fr.x(50)) + "\" y=\"" + fmt("%.0f", kHeight - 4) +
       "\" class=\"xl\">% of gait cycle (foot strike to foot strike)</text>\n";
  s += "<text x=\"12\" y=\"" + fmt("%.0f", (kPadTop + kHeight - kPadBottom) / 2) +
       "\" class=\"yl\" transform=\"rotate(-90 12 " +
       fmt("%.0f", (kPadTop + kHeight - kPadBottom) / 2) + ")\">deg</text>\n";
  const double toe_off[2] = {toe_off_right_percent, toe_off_left_percent};
  for (int side = 0; side < 2; ++side) {
    const CycleCurve& c = *curves[side];
    if (c.strides == 0) continue;
    std::string band =
        "<polygon class=\"band\" fill=\"" + std::string(kColour[side]) + "\" points=\"";
    for (int p = 0; p < kCyclePoints; ++p)
      band += fmt("%.1f,%.1f ", fr.x(p), fr.y(c.mean[p] + c.sd[p]));
    for (int p = kCyclePoints - 1; p >= 0; --p)
      band += fmt("%.1f,%.1f ", fr.x(p), fr.y(c.mean[p] - c.sd[p]));
    s += band + "\"/>\n";
    std::string line = "<polyline class=\"mean\" stroke=\"" + std::string(kColour[side]) +
                       "\" data-side=\"" + (side == kRight ? "r" : "l") + "\" points=\"";
    for (int p = 0; p < kCyclePoints; ++p)
      line += fmt("%.1f,%.1f ", fr.x(p), fr.y(c.mean[p]));
    s += line + "\"/>\n";
    if (std::isfinite(toe_off[side])) {
      s += "<line class=\"toeoff\" stroke=\"" + std::string(kColour[side]) + "\" x1=\"" +
           fmt("%.1f", fr.x(toe_off[side])) + "\" x2=\"" + fmt("%.1f", fr.x(toe_off[side])) +
           "\" y1=\"" + fmt("%.1f", fr.y(fr.y_max)) + "\" y2=\"" + fmt("%.1f", fr.y(fr.y_min)) +
           "\"/>\n";
    }
  }
  s += "</svg>\n";
  return s;
}

}  // namespace stridecam
