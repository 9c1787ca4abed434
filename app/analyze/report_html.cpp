#include "app/analyze/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "algo/gait/cycle_curves.hpp"
#include "app/analyze/published_norms.hpp"
#include "app/analyze/svg_plot.hpp"
#include "app/analyze/timeline_plot.hpp"

namespace stridecam {
namespace {

constexpr const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:24px;color:#222;max-width:1120px}
h1{font-size:22px;margin:0 0 4px}h2{font-size:17px;margin:22px 0 8px}
p.meta{color:#555;margin:0 0 12px}
table{border-collapse:collapse;font-size:13px;margin-bottom:8px}
th,td{border:1px solid #ccc;padding:4px 8px;text-align:right}
th:first-child,td:first-child{text-align:left}
thead th{background:#eee}
.na{color:#999}
.plots{display:flex;flex-wrap:wrap;gap:8px}
.plot{border:1px solid #ddd;background:#fff}
.pt{font-size:14px;font-weight:bold}.xl{font-size:11px;text-anchor:middle}
.yl{font-size:11px;text-anchor:end}.grid{stroke:#e4e4e4;stroke-width:1}
.band{opacity:0.18;stroke:none}.mean{fill:none;stroke-width:2}
.toeoff{stroke-dasharray:4 3;stroke-width:1}
.untracked{fill:#bbb;opacity:0.35}.lowfit{fill:#e67e22;opacity:0.35}
.fitline{fill:none;stroke-width:1}
.key span{display:inline-block;width:18px;height:3px;vertical-align:middle;margin:0 4px 0 12px}
ul.notes{color:#8a4b00}
</style>)";

std::string cell(double v, int decimals) {
  if (!std::isfinite(v)) return "<td class=\"na\">&ndash;</td>";
  char buf[48];
  std::snprintf(buf, sizeof buf, "<td>%.*f</td>", decimals, v);
  return buf;
}

std::string cell(const Stat& s, int decimals) {
  if (s.n == 0 || !std::isfinite(s.mean)) return "<td class=\"na\">&ndash;</td>";
  char buf[80];
  std::snprintf(buf, sizeof buf, "<td>%.*f &plusmn; %.*f</td>", decimals, s.mean, decimals, s.sd);
  return buf;
}

struct Row {
  const char* label;
  Stat GaitParameters::*stat;
  int decimals;
  double PublishedNorm::*norm;  // null: no published value
};

const Row kRows[] = {
    {"Stride frequency (Hz)", &GaitParameters::stride_frequency_hz, 3,
     &PublishedNorm::stride_frequency_hz},
    {"Cadence (steps/min)", &GaitParameters::cadence_spm, 1, nullptr},
    {"Stride length (m)", &GaitParameters::stride_length_m, 3, &PublishedNorm::stride_length_m},
    {"Step length (m)", &GaitParameters::step_length_m, 3, nullptr},
    {"Contact time (s)", &GaitParameters::contact_time_s, 3, &PublishedNorm::contact_time_s},
    {"Flight time (s)", &GaitParameters::flight_time_s, 3, &PublishedNorm::flight_time_s},
    {"Duty factor", &GaitParameters::duty_factor, 3, nullptr},
    {"Stride angle (deg)", &GaitParameters::stride_angle_deg, 2, &PublishedNorm::stride_angle_deg},
};

constexpr const char* kAngleConventions =
    "<p class=\"meta\">Angles in degrees in the runner's frame (contract section 1): segments "
    "from vertical, + forward; hip = thigh + trunk, knee = thigh &minus; shank (+ flexed), "
    "ankle = foot &minus; shank &minus; 90 (+ dorsiflexed).</p>\n";

std::string parameter_table(const GaitAnalysis& a) {
  std::string s =
      "<table id=\"parameters\"><thead><tr><th>Parameter</th><th>Right</th>"
      "<th>Left</th><th>Both</th>";
  for (const PublishedNorm& n : kPublishedNorms) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "<th>Published, %.2f m/s%s</th>", n.speed_mps,
                  n.speed_implied ? " (implied)" : "");
    s += buf;
  }
  s += "</tr></thead><tbody>\n";
  char strides[96];
  std::snprintf(strides, sizeof strides, "<tr><td>Strides</td><td>%d</td><td>%d</td><td>%d</td>",
                a.side[kRight].strides, a.side[kLeft].strides, a.all.strides);
  s += strides;
  for (std::size_t i = 0; i < std::size(kPublishedNorms); ++i)
    s += "<td class=\"na\"></td>";
  s += "</tr>\n";
  if (a.all.steps > 0) {
    std::snprintf(strides, sizeof strides,
                  "<tr><td>Whole steps</td><td>%d</td><td>%d</td><td>%d</td>", a.side[kRight].steps,
                  a.side[kLeft].steps, a.all.steps);
    s += strides;
    for (std::size_t i = 0; i < std::size(kPublishedNorms); ++i)
      s += "<td class=\"na\"></td>";
    s += "</tr>\n";
  }
  for (const Row& r : kRows) {
    s += std::string("<tr><td>") + r.label + "</td>" + cell(a.side[kRight].*r.stat, r.decimals) +
         cell(a.side[kLeft].*r.stat, r.decimals) + cell(a.all.*r.stat, r.decimals);
    for (const PublishedNorm& n : kPublishedNorms)
      s += r.norm ? cell(n.*r.norm, r.decimals) : cell(NAN, 0);
    s += "</tr>\n";
  }
  s += a.all.steps > 0 ? "</tbody></table>\n<p class=\"meta\">Mean &plusmn; SD over whole steps "
                         "(no stride is complete; a stride taken as two steps). Published columns:"
                       : "</tbody></table>\n<p class=\"meta\">Mean &plusmn; SD over complete "
                         "strides. Published columns:";
  for (const PublishedNorm& n : kPublishedNorms) {
    char buf[256];
    std::snprintf(buf, sizeof buf, " %.2f m/s: %s.", n.speed_mps, n.source);
    s += buf;
  }
  s += "</p>\n";
  return s;
}

std::string plots(const CycleCurves& c, int first, int last) {
  std::string s = "<div class=\"plots\">\n";
  for (int ch = first; ch <= last; ++ch) {
    const auto channel = static_cast<CycleChannel>(ch);
    std::string title = cycle_channel_name(channel);
    title[0] = static_cast<char>(title[0] - 'a' + 'A');
    title += ch >= kCycHip ? " angle" : " segment angle";
    s += cycle_plot_svg(title, c.curve[kRight][ch], c.curve[kLeft][ch], c.toe_off_percent[kRight],
                        c.toe_off_percent[kLeft]);
  }
  return s + "</div>\n";
}

std::string knee_timeline(const GaitAnalysis& a, std::span<const TrackedFrame> frames) {
  const std::size_t n = std::min(frames.size(), a.angles.size());
  std::vector<double> knee[2];
  std::vector<std::uint8_t> tracked(n);
  std::vector<float> fit(n);
  for (int side = 0; side < 2; ++side)
    knee[side].resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    tracked[i] = frames[i].valid && a.angles_valid[i] ? 1 : 0;  // as angles.csv's valid
    fit[i] = frames[i].fit;
    const JointAngles j = joint_angles_from(a.angles[i]);
    for (int side = 0; side < 2; ++side)
      knee[side][i] = j.knee_deg[side];
  }
  char title[128];
  std::snprintf(title, sizeof title,
                "Knee angle over the session (s); shaded: fit below %.2f, grey: not tracked",
                static_cast<double>(kLowFit));
  return "<h2>Tracking over the session</h2>\n" +
         timeline_plot_svg(title, {a.fps, knee[kRight], knee[kLeft], tracked, fit, kLowFit});
}

}  // namespace

std::string format_report_html(const GaitAnalysis& a, const AnalysisScene& scene,
                               std::span<const TrackedFrame> frames) {
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<title>stridecam report</title>\n";
  s += kStyle;
  s += "</head><body>\n<h1>stridecam running analysis</h1>\n";
  char meta[512];
  char speed[64] = "unknown";
  if (std::isfinite(a.belt_speed_mps)) {
    std::snprintf(speed, sizeof speed, "%.2f m/s (%s)", a.belt_speed_mps,
                  a.belt_speed_source == BeltSpeedSource::kGiven ? "given" : "estimated");
  }
  std::snprintf(meta, sizeof meta,
                "<p class=\"meta\">%s &middot; %.2f fps &middot; %lld frames, %lld with the runner "
                "tracked &middot; %d complete strides &middot; %s &middot; belt speed %s</p>\n",
                scene.video_name.empty() ? "video" : scene.video_name.c_str(), a.fps,
                static_cast<long long>(a.frames), static_cast<long long>(a.valid_frames),
                a.all.strides, a.treadmill ? "treadmill" : "not a treadmill", speed);
  s += meta;
  if (!a.notes.empty()) {
    s += "<ul class=\"notes\">";
    for (const std::string& n : a.notes)
      s += "<li>" + n + "</li>";
    s += "</ul>\n";
  }
  s += "<h2>Spatio-temporal parameters</h2>\n" + parameter_table(a);
  const std::string timeline = knee_timeline(a, frames);
  if (a.strides.empty()) {
    s += "<p class=\"meta\" id=\"no-curves\">No complete stride in the video, so no angle "
         "curves over the gait cycle (angles.csv has every tracked frame).</p>\n";
    return s + timeline + kAngleConventions + "</body></html>\n";
  }
  const CycleCurves curves = cycle_curves(a);
  s += "<p class=\"key\">Mean &plusmn; 1 SD over strides:<span style=\"background:#c0392b\">"
       "</span>right<span style=\"background:#2062b0\"></span>left; dashed: toe-off</p>\n";
  s += "<h2>Segment angles over the gait cycle</h2>\n" + plots(curves, kCycTrunk, kCycFoot);
  s += "<h2>Joint angles over the gait cycle</h2>\n" + plots(curves, kCycHip, kCycAnkle);
  return s + timeline + kAngleConventions + "</body></html>\n";
}

}  // namespace stridecam
