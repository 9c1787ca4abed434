// The plain 2D-trajectory CSV, so any motion source can drive the generator.
//
//   # stridecam-motion-2d v1: metres, X forward, Y up (sagittal plane)
//   # belt_speed_mps=3.5            (optional; else estimated from the stance foot)
//   # subject_height_m=1.81         (optional)
//   # event,r,foot_strike,0.2600    (optional, repeated; else detected from the soles)
//   time_s,r_hip_x,r_hip_y,r_knee_x,...,l_toe_y[,lumbosacral_x,...,l_wrist_y]
//
// Rows are uniformly sampled. The ten leg points (hip, knee, ankle, heel, toe
// tip per side) are required, in any column order; lumbosacral, and neck +
// head + shoulders/elbows/wrists as a group, are optional and synthesised when
// absent.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/synth/motion.hpp"

namespace stridecam::synth {

Status load_motion_csv(const std::filesystem::path& file, Motion* out) {
  std::ifstream in(file);
  if (!in)
    return Status::error(StatusCode::kNotFound, "cannot open motion file '%s'", file.c_str());
  *out = Motion{};
  out->source = file.filename().string();
  std::string line;
  std::vector<int> col_point, col_axis;  // per column: point (-1 = time/unknown), 0 = x, 1 = y
  int time_col = -1;
  std::vector<double> times;
  std::vector<bool> seen(kNumPoints, false);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      char side = 0, kind[32] = {};
      double v = 0;
      if (std::sscanf(line.c_str(), "# belt_speed_mps=%lf", &v) == 1) {
        out->belt_speed_mps = v;
        out->belt_speed_source = "motion file";
      } else if (std::sscanf(line.c_str(), "# subject_height_m=%lf", &v) == 1) {
        out->subject_height_m = v;
      } else if (std::sscanf(line.c_str(), "# event,%c,%31[a-z_],%lf", &side, kind, &v) == 3) {
        out->events.push_back(
            {side == 'l' ? kLeft : kRight, std::string(kind) == "foot_strike", v});
      } else if (line.find("force_plate") != std::string::npos) {
        out->events_from_force_plate = true;
      }
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    if (time_col < 0 && col_point.empty()) {  // header
      int c = 0;
      while (std::getline(ss, cell, ',')) {
        int point = -1, axis = 0;
        if (cell == "time_s") time_col = c;
        for (int p = 0; p < kNumPoints; ++p) {
          const std::string stem = point_name(static_cast<Point>(p));
          if (cell == stem + "_x") point = p, axis = 0;
          if (cell == stem + "_y") point = p, axis = 1;
        }
        if (point >= 0) seen[point] = true;
        col_point.push_back(point);
        col_axis.push_back(axis);
        ++c;
      }
      if (time_col < 0)
        return Status::error(StatusCode::kInvalidArgument, "motion file '%s' has no time_s column",
                             file.c_str());
      for (int p = 0; p < kNumLegPoints; ++p)
        if (!seen[p])
          return Status::error(StatusCode::kInvalidArgument, "motion file '%s' lacks %s_x/_y",
                               file.c_str(), point_name(static_cast<Point>(p)));
      continue;
    }
    PointSet ps;
    for (auto& p : ps)
      p.setZero();
    int c = 0;
    while (std::getline(ss, cell, ',')) {
      if (c >= static_cast<int>(col_point.size())) break;
      const double v = std::strtod(cell.c_str(), nullptr);
      if (c == time_col) times.push_back(v);
      if (col_point[c] >= 0) ps[col_point[c]][col_axis[c]] = v;
      ++c;
    }
    if (c != static_cast<int>(col_point.size()))
      return Status::error(StatusCode::kDataLoss, "motion file '%s' has a short row", file.c_str());
    out->frames.push_back(ps);
  }
  if (out->frames.size() < 8)
    return Status::error(StatusCode::kInvalidArgument, "motion file '%s' has too few rows",
                         file.c_str());
  const double dt = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  if (!(dt > 0))
    return Status::error(StatusCode::kInvalidArgument, "motion file '%s' has no increasing time",
                         file.c_str());
  out->rate_hz = 1.0 / dt;
  // Event times are given on the file's clock; the motion starts at t = 0.
  for (GaitEvent& e : out->events)
    e.time_s -= times.front();
  out->has_lumbosacral = seen[kLumbosacral];
  out->has_upper_body = true;
  for (int p = kNeck; p < kNumPoints; ++p)
    out->has_upper_body = out->has_upper_body && seen[p];
  return Status::ok();
}

Status save_motion_csv(const Motion& m, const std::filesystem::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
  std::fprintf(f, "# stridecam-motion-2d v1: metres, X forward, Y up (sagittal plane)\n");
  std::fprintf(f, "# source: %s\n", m.source.c_str());
  if (m.events_from_force_plate) std::fprintf(f, "# events: force_plate\n");
  std::fprintf(f, "# belt_speed_mps=%.4f\n# subject_height_m=%.3f\n", m.belt_speed_mps,
               m.subject_height_m);
  for (const GaitEvent& e : m.events)
    std::fprintf(f, "# event,%c,%s,%.6f\n", e.side == kRight ? 'r' : 'l',
                 e.foot_strike ? "foot_strike" : "toe_off", e.time_s);
  std::fprintf(f, "time_s");
  for (int p = 0; p < kNumPoints; ++p)
    std::fprintf(f, ",%s_x,%s_y", point_name(static_cast<Point>(p)),
                 point_name(static_cast<Point>(p)));
  std::fprintf(f, "\n");
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    std::fprintf(f, "%.9f", static_cast<double>(i) / m.rate_hz);
    for (const auto& p : m.frames[i])
      std::fprintf(f, ",%.6f,%.6f", p.x(), p.y());
    std::fprintf(f, "\n");
  }
  const bool ok = std::fclose(f) == 0;
  return ok ? Status::ok() : Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
}

}  // namespace stridecam::synth
