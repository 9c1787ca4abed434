#include "app/analyze/timeline_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stridecam {
namespace {

constexpr double kWidth = 1050, kHeight = 260;
constexpr double kPadLeft = 48, kPadRight = 12, kPadTop = 28;
constexpr double kPlotBottom = 180;                     // angle panel: kPadTop .. kPlotBottom
constexpr double kFitTop = 196, kFitBottom = 236;       // fit strip
constexpr std::size_t kMaxPoints = 1500;                // per line: long sessions are decimated
const char* const kColour[2] = {"#c0392b", "#2062b0"};  // right red, left blue

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// Consecutive frames [first, end) for which `shaded` holds, as rectangles
// over both panels.
template <typename Pred>
std::string shade_runs(std::size_t n, double x_per_frame, const char* cls, Pred shaded) {
  std::string s;
  for (std::size_t f = 0; f < n;) {
    if (!shaded(f)) {
      ++f;
      continue;
    }
    std::size_t end = f + 1;
    while (end < n && shaded(end))
      ++end;
    const double x0 = kPadLeft + x_per_frame * static_cast<double>(f);
    const double w = std::max(1.0, x_per_frame * static_cast<double>(end - f));
    s += "<rect class=\"" + std::string(cls) + "\" x=\"" +
         fmt("%.1f\" y=\"%.0f\" width=\"%.1f\" height=\"%.0f\"/>\n", x0, kPadTop, w,
             kFitBottom - kPadTop);
    f = end;
  }
  return s;
}

}  // namespace

std::string timeline_plot_svg(const std::string& title, const TimelineInput& in) {
  const std::size_t n =
      std::min({in.right_deg.size(), in.left_deg.size(), in.tracked.size(), in.fit.size()});
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t f = 0; f < n; ++f) {
    if (!in.tracked[f]) continue;
    lo = std::min({lo, in.right_deg[f], in.left_deg[f]});
    hi = std::max({hi, in.right_deg[f], in.left_deg[f]});
  }
  if (!(hi > lo)) {
    lo = -10;
    hi = 10;
  }
  const double step = (hi - lo) > 120 ? 40 : (hi - lo) > 60 ? 20 : (hi - lo) > 25 ? 10 : 5;
  const double y_min = std::floor(lo / step) * step, y_max = std::ceil(hi / step) * step;
  const double plot_w = kWidth - kPadLeft - kPadRight;
  const double x_per_frame = n > 0 ? plot_w / static_cast<double>(n) : 0;
  const auto x = [&](std::size_t f) { return kPadLeft + x_per_frame * static_cast<double>(f); };
  const auto y = [&](double v) {
    return kPadTop + (kPlotBottom - kPadTop) * (y_max - v) / (y_max - y_min);
  };
  const auto fit_y = [&](double v) { return kFitBottom - (kFitBottom - kFitTop) * v; };

  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot timeline\" width=\"" +
                  fmt("%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" role=\"img\">\n", kWidth,
                      kHeight, kWidth, kHeight);
  s += "<title>" + title + "</title>\n";
  s += "<text x=\"" + fmt("%.0f", kPadLeft) + "\" y=\"18\" class=\"pt\">" + title + "</text>\n";
  s += shade_runs(n, x_per_frame, "untracked", [&](std::size_t f) { return !in.tracked[f]; });
  s += shade_runs(n, x_per_frame, "lowfit",
                  [&](std::size_t f) { return in.tracked[f] && in.fit[f] < in.low_fit; });
  for (double v = y_min; v <= y_max + 1e-9; v += step) {
    s += "<line x1=\"" + fmt("%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f", x(0), x(n), y(v), y(v)) +
         "\" class=\"grid\"/>\n";
    s += "<text x=\"" + fmt("%.0f\" y=\"%.1f", kPadLeft - 6, y(v) + 4) + "\" class=\"yl\">" +
         fmt("%.0f", v) + "</text>\n";
  }
  const double seconds = in.fps > 0 ? static_cast<double>(n) / in.fps : 0;
  const double tick_s = seconds > 60 ? 10 : seconds > 20 ? 5 : 1;
  for (double t = 0; in.fps > 0 && t <= seconds + 1e-9; t += tick_s) {
    s += "<text x=\"" + fmt("%.1f\" y=\"%.0f", x(0) + plot_w * t / seconds, kHeight - 8) +
         "\" class=\"xl\">" + fmt("%.0f", t) + "</text>\n";
  }
  s += "<text x=\"" + fmt("%.0f\" y=\"%.0f", kPadLeft - 6, fit_y(0.5) + 4) +
       "\" class=\"yl\">fit</text>\n";
  s += "<line class=\"grid\" x1=\"" +
       fmt("%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f", x(0), x(n), fit_y(in.low_fit),
           fit_y(in.low_fit)) +
       "\"/>\n";
  const std::size_t stride = n > kMaxPoints ? (n + kMaxPoints - 1) / kMaxPoints : 1;
  // A line breaks where the runner was not tracked.
  const auto polyline = [&](const char* cls, const char* colour, auto value) {
    std::string out, points;
    const auto flush = [&] {
      if (!points.empty())
        out += "<polyline class=\"" + std::string(cls) + "\" stroke=\"" + colour + "\" points=\"" +
               points + "\"/>\n";
      points.clear();
    };
    for (std::size_t f = 0; f < n; f += stride) {
      if (!in.tracked[f]) {
        flush();
        continue;
      }
      points += fmt("%.1f,%.1f ", x(f), value(f));
    }
    flush();
    return out;
  };
  for (int side = 0; side < 2; ++side) {
    const std::span<const double> v = side == 0 ? in.right_deg : in.left_deg;
    s += polyline("mean", kColour[side], [&](std::size_t f) { return y(v[f]); });
  }
  s += polyline("fitline", "#555", [&](std::size_t f) { return fit_y(in.fit[f]); });
  s += "</svg>\n";
  return s;
}

}  // namespace stridecam
