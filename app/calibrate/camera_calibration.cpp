#include "app/calibrate/camera_calibration.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "drivers/storage/atomic_file.hpp"

namespace stridecam {
namespace {

constexpr const char* kMagic = "stridecam-calibration 1";

Status corrupt(const std::string& name, const char* what) {
  return Status::error(StatusCode::kDataLoss, "calibration file '%s' is corrupt: %s", name.c_str(),
                       what);
}

// Reads exactly `count` finite numbers from the rest of a line.
// A size or count read as a number (truncated toward zero); false outside
// int's range, where the conversion would be undefined.
bool to_int(double value, int& out) {
  if (!(value > -2147483649.0 && value < 2147483648.0)) return false;
  out = static_cast<int>(value);
  return true;
}

bool numbers(std::istringstream& in, std::vector<double>& out, std::size_t count) {
  out.clear();
  double v = 0;
  while (in >> v)
    out.push_back(v);
  if (!in.eof()) return false;  // something that is not a number
  if (out.size() != count) return false;
  for (double x : out)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

std::string format_calibration(const CameraCalibration& c) {
  char buf[1024];
  int n = std::snprintf(buf, sizeof buf,
                        "%s\nimage_size %d %d\ncamera_matrix %.6f %.6f %.6f %.6f\n"
                        "distortion %.8g %.8g %.8g %.8g %.8g\nreprojection_error_px %.6f\n"
                        "views %d\nboard %d %d %.4f\n",
                        kMagic, c.width_px, c.height_px, c.fx, c.fy, c.cx, c.cy, c.k1, c.k2, c.p1,
                        c.p2, c.k3, c.reprojection_error_px, c.views, c.board_cols, c.board_rows,
                        c.square_mm);
  std::string out(buf, static_cast<std::size_t>(n));
  if (c.plane_px_per_m) {
    n = std::snprintf(buf, sizeof buf, "plane_px_per_m %.6f\n", *c.plane_px_per_m);
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

Result<CameraCalibration> parse_calibration(std::string_view text, const std::string& name) {
  std::istringstream lines{std::string(text)};
  std::string line;
  if (!std::getline(lines, line) || line != kMagic)
    return corrupt(name, "it does not start with 'stridecam-calibration 1'");
  const std::map<std::string, std::size_t> arity = {
      {"image_size", 2}, {"camera_matrix", 4},         {"distortion", 5},    {"views", 1},
      {"board", 3},      {"reprojection_error_px", 1}, {"plane_px_per_m", 1}};
  std::map<std::string, std::vector<double>> values;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string key;
    in >> key;
    const auto it = arity.find(key);
    if (it == arity.end()) return corrupt(name, ("unknown entry '" + key + "'").c_str());
    if (values.count(key)) return corrupt(name, ("'" + key + "' appears twice").c_str());
    std::vector<double> v;
    if (!numbers(in, v, it->second))
      return corrupt(name,
                     ("'" + key + "' needs " + std::to_string(it->second) + " numbers").c_str());
    values[key] = v;
  }
  for (const auto& [key, count] : arity) {
    if (key != "plane_px_per_m" && !values.count(key))
      return corrupt(name, ("'" + key + "' is missing").c_str());
  }
  CameraCalibration c;
  if (!to_int(values["image_size"][0], c.width_px) ||
      !to_int(values["image_size"][1], c.height_px) || !to_int(values["views"][0], c.views) ||
      !to_int(values["board"][0], c.board_cols) || !to_int(values["board"][1], c.board_rows)) {
    return corrupt(name, "its values are out of range");
  }
  const auto& k = values["camera_matrix"];
  c.fx = k[0], c.fy = k[1], c.cx = k[2], c.cy = k[3];
  const auto& d = values["distortion"];
  c.k1 = d[0], c.k2 = d[1], c.p1 = d[2], c.p2 = d[3], c.k3 = d[4];
  c.reprojection_error_px = values["reprojection_error_px"][0];
  c.square_mm = values["board"][2];
  if (values.count("plane_px_per_m")) c.plane_px_per_m = values["plane_px_per_m"][0];
  if (c.width_px <= 0 || c.height_px <= 0 || c.fx <= 0 || c.fy <= 0 || c.cx < 0 ||
      c.cx > c.width_px || c.cy < 0 || c.cy > c.height_px || c.views < 1 ||
      c.reprojection_error_px < 0 || (c.plane_px_per_m && *c.plane_px_per_m <= 0)) {
    return corrupt(name, "its values are out of range");
  }
  return c;
}

Result<CameraCalibration> load_calibration(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Status::error(StatusCode::kNotFound, "calibration file '%s' does not exist",
                         path.c_str());
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in.good() && !in.eof()) {
    return Status::error(StatusCode::kIoError, "cannot read calibration file '%s'", path.c_str());
  }
  return parse_calibration(ss.str(), std::filesystem::path(path).filename().string());
}

Status save_calibration(const CameraCalibration& c, const std::string& path) {
  const std::filesystem::path p(path);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  AtomicFile file;
  STRIDECAM_RETURN_IF_ERROR(file.open(dir, p.filename().string()));
  STRIDECAM_RETURN_IF_ERROR(file.write(format_calibration(c)));
  return file.commit();
}

}  // namespace stridecam
