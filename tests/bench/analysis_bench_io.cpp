#include "tests/bench/analysis_bench_io.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace stridecam::bench {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ','))
    out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The number after "key": in a flat JSON text; NaN if absent.
double json_number(const std::string& text, const std::string& key, std::size_t from = 0) {
  const std::size_t at = text.find("\"" + key + "\":", from);
  if (at == std::string::npos) return NAN;
  return std::strtod(text.c_str() + at + key.size() + 3, nullptr);
}

std::optional<CameraCalibration> lens_from(const std::string& scene, int width, int height) {
  const double k1 = json_number(scene, "k1"), k2 = json_number(scene, "k2");
  if ((k1 == 0 || std::isnan(k1)) && (k2 == 0 || std::isnan(k2))) return std::nullopt;
  CameraCalibration lens;
  lens.width_px = width;
  lens.height_px = height;
  lens.fx = lens.fy = json_number(scene, "f_px");
  lens.cx = json_number(scene, "cx");
  lens.cy = json_number(scene, "cy");
  lens.k1 = k1;
  lens.k2 = k2;
  return lens;
}

Status missing(const std::filesystem::path& p) {
  return Status::error(StatusCode::kNotFound, "truth file '%s' is missing or empty",
                       p.string().c_str());
}

}  // namespace

Status load_analysis_truth(const std::filesystem::path& dir, AnalysisTruth* t) {
  const std::string scene = slurp(dir / "scene.json");
  if (scene.empty()) return missing(dir / "scene.json");
  t->fps = json_number(scene, "fps");
  t->width = static_cast<int>(json_number(scene, "width"));
  t->height = static_cast<int>(json_number(scene, "height"));
  t->px_per_m = json_number(scene, "pixels_per_metre");
  t->belt_line_y_px = json_number(scene, "belt_line_y_px");
  const double tilt = json_number(scene, "tilt_deg");  // the domain's camera roll
  t->camera_roll_deg = std::isfinite(tilt) ? tilt : 0.0;
  t->belt_speed_mps = json_number(scene, "belt_speed_mps");
  t->subject_height_m = json_number(scene, "subject_height_m");
  t->lens = lens_from(scene, t->width, t->height);

  const std::string summary = slurp(dir / "summary.json");
  if (summary.empty()) return missing(dir / "summary.json");
  const std::size_t per_side = summary.find("\"per_side\"");
  for (const char* key : {"strides", "stride_frequency_hz", "cadence_spm", "stride_length_m",
                          "contact_time_s", "flight_time_s", "duty_factor", "stride_angle_deg"}) {
    const std::size_t at = summary.find(std::string("\"") + key + "\":");
    if (at != std::string::npos && at < per_side) t->summary[key] = json_number(summary, key);
  }

  std::ifstream joints(dir / "joints.csv");
  std::string line;
  if (!std::getline(joints, line)) return missing(dir / "joints.csv");
  const auto header = split_csv(line);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  };
  const char* names[kJointCount] = {"neck",   "lumbosacral", "r_hip",   "l_hip",
                                    "r_knee", "l_knee",      "r_ankle", "l_ankle",
                                    "r_heel", "l_heel",      "r_toe",   "l_toe"};
  int cx[kJointCount], cy[kJointCount];
  for (int j = 0; j < kJointCount; ++j) {
    cx[j] = column(std::string(names[j]) + "_x");
    cy[j] = column(std::string(names[j]) + "_y");
    if (cx[j] < 0 || cy[j] < 0) {
      return Status::error(StatusCode::kDataLoss, "joints.csv has no column %s_x/_y", names[j]);
    }
  }
  const int valid_col = column("valid");
  while (std::getline(joints, line)) {
    const auto f = split_csv(line);
    TrackedFrame frame;
    frame.valid = f[static_cast<std::size_t>(valid_col)] == "1";
    if (frame.valid) {
      for (int j = 0; j < kJointCount; ++j) {
        frame.joints_px[static_cast<std::size_t>(j)] = {
            std::strtof(f[static_cast<std::size_t>(cx[j])].c_str(), nullptr),
            std::strtof(f[static_cast<std::size_t>(cy[j])].c_str(), nullptr)};
      }
    }
    t->frames.push_back(frame);
  }

  std::ifstream angles(dir / "angles.csv");
  if (!std::getline(angles, line)) return missing(dir / "angles.csv");
  for (std::size_t i = 0; std::getline(angles, line) && i < t->frames.size(); ++i) {
    const auto f = split_csv(line);
    if (f.size() < 11 || f[2] != "1") continue;
    for (int c = 0; c < kSegmentAngleChannels; ++c)  // angles.csv has the same column order
      segment_angle(t->frames[i].angles, c) =
          std::strtof(f[static_cast<std::size_t>(3 + c)].c_str(), nullptr);
  }

  std::ifstream events(dir / "events.csv");
  if (!std::getline(events, line)) return missing(dir / "events.csv");
  while (std::getline(events, line)) {
    const auto f = split_csv(line);
    if (f.size() < 4) continue;
    GaitEvent e;
    e.side = f[0] == "r" ? kRight : kLeft;
    e.type = f[1] == "foot_strike" ? GaitEventType::kFootStrike : GaitEventType::kToeOff;
    e.time_s = std::strtod(f[3].c_str(), nullptr);
    e.frame = e.time_s * t->fps;
    t->events.push_back(e);
  }
  return Status::ok();
}

std::optional<CameraCalibration> load_scene_lens(const std::filesystem::path& dir) {
  const std::string scene = slurp(dir / "scene.json");
  if (scene.empty()) return std::nullopt;
  return lens_from(scene, static_cast<int>(json_number(scene, "width")),
                   static_cast<int>(json_number(scene, "height")));
}

}  // namespace stridecam::bench
