// Shared motion utilities: interpolation, filtering, and prepare_motion(),
// which brings every source to the same footing (belt at Y = 0, body centred,
// gait events, belt speed, upper body).
#include "tests/synth/motion.hpp"

#include <algorithm>
#include <cmath>

#include "tests/synth/upper_body.hpp"

namespace stridecam::synth {

const char* point_name(Point p) {
  static constexpr const char* kNames[kNumPoints] = {
      "r_hip",   "r_knee",  "r_ankle",    "r_heel",      "r_toe",  "l_hip", "l_knee",
      "l_ankle", "l_heel",  "l_toe",      "lumbosacral", "neck",   "head",  "r_shoulder",
      "r_elbow", "r_wrist", "l_shoulder", "l_elbow",     "l_wrist"};
  return kNames[p];
}

PointSet sample_motion(const Motion& motion, double t_s) {
  const int n = static_cast<int>(motion.frames.size());
  const double u = std::clamp(t_s * motion.rate_hz, 0.0, static_cast<double>(n - 1));
  const int i = std::min(static_cast<int>(u), n - 2 < 0 ? 0 : n - 2);
  const double f = u - i;
  const auto at = [&](int k) -> const PointSet& { return motion.frames[std::clamp(k, 0, n - 1)]; };
  const PointSet& p0 = at(i - 1);
  const PointSet& p1 = at(i);
  const PointSet& p2 = at(i + 1);
  const PointSet& p3 = at(i + 2);
  const double f2 = f * f, f3 = f2 * f;
  // Catmull-Rom weights: smooth velocities at 60..240 fps from 150 Hz data.
  const double w0 = -0.5 * f3 + f2 - 0.5 * f;
  const double w1 = 1.5 * f3 - 2.5 * f2 + 1.0;
  const double w2 = -1.5 * f3 + 2.0 * f2 + 0.5 * f;
  const double w3 = 0.5 * f3 - 0.5 * f2;
  PointSet out;
  for (int k = 0; k < kNumPoints; ++k)
    out[k] = w0 * p0[k] + w1 * p1[k] + w2 * p2[k] + w3 * p3[k];
  return out;
}

void lowpass_filtfilt(std::vector<double>& x, double rate_hz, double cutoff_hz) {
  const int n = static_cast<int>(x.size());
  if (n < 4) return;
  const double k = std::tan(M_PI * cutoff_hz / rate_hz);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  const double b0 = k * k * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (k * k - 1.0) * norm;
  const double a2 = (1.0 - std::sqrt(2.0) * k + k * k) * norm;
  // Odd reflection at both ends keeps the ends free of start-up transients.
  const int pad = std::min(n - 1, static_cast<int>(3.0 * rate_hz / cutoff_hz));
  std::vector<double> y(static_cast<std::size_t>(n + 2 * pad));
  for (int i = 0; i < pad; ++i)
    y[i] = 2.0 * x[0] - x[pad - i];
  for (int i = 0; i < n; ++i)
    y[pad + i] = x[i];
  for (int i = 0; i < pad; ++i)
    y[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
  const auto pass = [&](std::vector<double>& s) {
    double x1 = s[0], x2 = s[0], y1 = s[0], y2 = s[0];
    for (double& v : s) {
      const double out = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = v;
      y2 = y1;
      y1 = out;
      v = out;
    }
  };
  pass(y);
  std::reverse(y.begin(), y.end());
  pass(y);
  std::reverse(y.begin(), y.end());
  for (int i = 0; i < n; ++i)
    x[i] = y[pad + i];
}

Status load_motion(const std::filesystem::path& path, Motion* out) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return Status::error(StatusCode::kNotFound, "motion file '%s' does not exist", path.c_str());
  if (std::filesystem::is_directory(path, ec)) {
    if (std::filesystem::exists(path / "RBDS0041runT352.txt", ec))
      return load_fukuchi_rbds0041(path / "RBDS0041runT352.txt", out);
    return load_fukuchi_trial(path, out);
  }
  const std::string name = path.filename().string();
  if (name.rfind("RBDS0041run", 0) == 0) return load_fukuchi_rbds0041(path, out);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (name.find("_markers") != std::string::npos)
    return load_fukuchi_trial(path.parent_path(), out);
  if (ext == ".bvh") return load_bvh(path, out);
  if (ext == ".csv") return load_motion_csv(path, out);
  return Status::error(StatusCode::kInvalidArgument,
                       "motion file '%s' is neither a Fukuchi trial, a .csv nor a .bvh",
                       path.c_str());
}

namespace {

double lowest_sole_y(const PointSet& p, Side s) {
  return std::min(p[leg_point(s, kHeelOff)].y(), p[leg_point(s, kToeOff)].y());
}

// Contact from kinematics when no force plate exists: the sole within a few
// millimetres of the belt, with sub-frame interpolation of the crossings.
void detect_events_from_kinematics(Motion* m) {
  const double threshold_m = 0.02;
  m->events.clear();
  for (Side s : {kRight, kLeft}) {
    const std::size_t n = m->frames.size();
    for (std::size_t i = 1; i < n; ++i) {
      const double a = lowest_sole_y(m->frames[i - 1], s) - threshold_m;
      const double b = lowest_sole_y(m->frames[i], s) - threshold_m;
      if ((a > 0) == (b > 0)) continue;
      const double t = (static_cast<double>(i - 1) + a / (a - b)) / m->rate_hz;
      m->events.push_back({s, a > 0, t});
    }
  }
  std::sort(m->events.begin(), m->events.end(),
            [](const GaitEvent& x, const GaitEvent& y) { return x.time_s < y.time_s; });
}

// Strike at the heel's most anterior reach relative to the hip midpoint (a
// parabola through the peak sample), toe-off where the toe tip rises through 1 cm.
void detect_events_from_reach(Motion* m) {
  m->events.clear();
  const std::size_t n = m->frames.size();
  for (Side s : {kRight, kLeft}) {
    const auto reach = [&](std::size_t i) {
      const PointSet& p = m->frames[i];
      return p[leg_point(s, kHeelOff)].x() - 0.5 * (p[kRHip].x() + p[kLHip].x());
    };
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double a = reach(i - 1), b = reach(i), c = reach(i + 1);
      if (b > a && b >= c && m->frames[i][leg_point(s, kHeelOff)].y() < 0.1) {
        const double curvature = a - 2 * b + c;
        const double off = curvature != 0.0 ? 0.5 * (a - c) / curvature : 0.0;
        m->events.push_back(
            {s, true, (static_cast<double>(i) + off) / m->rate_hz + m->strike_offset_s});
      }
      const double y0 = m->frames[i - 1][leg_point(s, kToeOff)].y() - 0.01;
      const double y1 = m->frames[i][leg_point(s, kToeOff)].y() - 0.01;
      if (y0 <= 0.0 && y1 > 0.0) {
        const double t = (static_cast<double>(i - 1) + y0 / (y0 - y1)) / m->rate_hz;
        m->events.push_back({s, false, t + m->toe_off_offset_s});
      }
    }
  }
  std::sort(m->events.begin(), m->events.end(),
            [](const GaitEvent& x, const GaitEvent& y) { return x.time_s < y.time_s; });
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

Status prepare_motion(Motion* m) {
  if (m->frames.size() < 8 || m->rate_hz <= 0.0)
    return Status::error(StatusCode::kInvalidArgument, "motion '%s' has too few frames",
                         m->source.c_str());
  const std::size_t n = m->frames.size();
  // Mean forward velocity removed: fit x(t) of the hip midpoint by a line.
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / m->rate_hz;
    const double x = 0.5 * (m->frames[i][kRHip].x() + m->frames[i][kLHip].x());
    st += t, sx += x, stt += t * t, stx += t * x;
  }
  const double dn = static_cast<double>(n);
  const double slope = (dn * stx - st * sx) / (dn * stt - st * st);
  const double icpt = (sx - slope * st) / dn;
  if (m->belt_speed_mps <= 0.0 && slope > 0.5) {
    m->belt_speed_mps = slope;
    m->belt_speed_source = "removed mean forward velocity";
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = icpt + slope * static_cast<double>(i) / m->rate_hz;
    for (auto& p : m->frames[i])
      p.x() -= dx;
  }
  // Belt at Y = 0: the sole's lowest points during contact.
  std::vector<double> lows;
  for (const PointSet& p : m->frames)
    for (Side s : {kRight, kLeft})
      lows.push_back(lowest_sole_y(p, s));
  const double ground = percentile(lows, 0.03);
  for (PointSet& p : m->frames)
    for (auto& q : p)
      q.y() -= ground;
  if (m->events.empty()) {
    if (m->kinematic_events == KinematicEvents::kHeelReachToeLift)
      detect_events_from_reach(m);
    else
      detect_events_from_kinematics(m);
  }
  int strikes_r = 0;
  for (const GaitEvent& e : m->events)
    strikes_r += (e.side == kRight && e.foot_strike);
  if (strikes_r < 3)
    return Status::error(StatusCode::kInvalidArgument,
                         "motion '%s' holds fewer than two complete right strides",
                         m->source.c_str());
  if (m->belt_speed_mps <= 0.0) {
    m->belt_speed_mps = estimate_belt_speed(*m);
    m->belt_speed_source = "estimated from the stance foot";
  }
  if (!m->has_upper_body) synthesize_upper_body(m);
  return Status::ok();
}

}  // namespace stridecam::synth
