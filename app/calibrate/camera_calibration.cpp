#include "app/calibrate/camera_calibration.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <span>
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

// At most kExcerptChars of `text` fit to print: other bytes as \xNN, and
// "..." when cut, so a binary file's bytes never reach the terminal raw.
std::string printable_excerpt(std::string_view text) {
  constexpr std::size_t kExcerptChars = 24;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kExcerptChars; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  if (text.size() > kExcerptChars) out += "...";
  return out;
}

// Reads exactly `count` finite numbers from the rest of a line.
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

// What no real camera's calibration holds. Wide on purpose: a value outside
// these is a damaged or hand-edited file, not an unusual lens.
constexpr double kMaxImageSidePx = 16384;
constexpr double kMinFocalPerWidth = 0.02;  // a 175-degree field of view
constexpr double kMaxFocalPerWidth = 100;   // a 0.6-degree field of view
constexpr double kMaxPixelAspect = 2;       // fy / fx, and fx / fy
constexpr double kMaxRadialTerm = 1000;     // |k1|, |k2|, |k3|
constexpr double kMaxTangentialTerm = 1;    // |p1|, |p2|
constexpr double kMaxFileReprojectionErrorPx = 100;
constexpr double kMaxViews = 100000;
constexpr double kMinBoardCorners = 2, kMaxBoardCorners = 100;
constexpr double kMaxSquareMm = 1000;
constexpr double kMaxPlanePxPerM = 1e6;

enum class Range { kClosed, kAboveLow, kWholeNumbers };

struct Bound {
  const char* what;
  double value, lo, hi;
  const char* unit;
  Range range = Range::kClosed;
};

// The first value outside its bound, as "fx = 1e-09 px is impossible (...)".
std::string first_impossible(std::span<const Bound> bounds) {
  for (const Bound& b : bounds) {
    const bool inside = (b.range == Range::kAboveLow ? b.value > b.lo : b.value >= b.lo) &&
                        b.value <= b.hi &&
                        (b.range != Range::kWholeNumbers || b.value == std::floor(b.value));
    if (inside) continue;
    const char* range = b.range == Range::kWholeNumbers ? "a whole number from %g to %g"
                        : b.range == Range::kAboveLow   ? "above %g and at most %g"
                                                        : "%g to %g";
    char limits[80];
    std::snprintf(limits, sizeof limits, range, b.lo, b.hi);
    const char* space = *b.unit ? " " : "";
    char text[200];
    std::snprintf(text, sizeof text, "%s = %g%s%s is impossible (%s%s%s)", b.what, b.value, space,
                  b.unit, limits, space, b.unit);
    return text;
  }
  return "";
}

std::array<Bound, 5> count_bounds(double width, double height, double views, double cols,
                                  double rows) {
  constexpr Range kWhole = Range::kWholeNumbers;
  return {{{"image width", width, 1, kMaxImageSidePx, "px", kWhole},
           {"image height", height, 1, kMaxImageSidePx, "px", kWhole},
           {"views", views, 1, kMaxViews, "", kWhole},
           {"board columns", cols, kMinBoardCorners, kMaxBoardCorners, "corners", kWhole},
           {"board rows", rows, kMinBoardCorners, kMaxBoardCorners, "corners", kWhole}}};
}

// Field of view across the image width, in degrees.
double horizontal_fov_deg(const CameraCalibration& c) {
  return 2 * std::atan(c.width_px / (2 * c.fx)) * 180 / std::numbers::pi;
}

}  // namespace

std::string impossible_calibration_value(const CameraCalibration& c) {
  const auto counts = count_bounds(c.width_px, c.height_px, c.views, c.board_cols, c.board_rows);
  if (std::string why = first_impossible(counts); !why.empty()) return why;
  const double w = c.width_px, h = c.height_px;
  const Bound values[] = {
      {"fx", c.fx, kMinFocalPerWidth * w, kMaxFocalPerWidth * w, "px"},
      {"fy", c.fy, c.fx / kMaxPixelAspect, c.fx * kMaxPixelAspect, "px"},
      {"cx", c.cx, 0, w, "px"},
      {"cy", c.cy, 0, h, "px"},
      {"k1", c.k1, -kMaxRadialTerm, kMaxRadialTerm, ""},
      {"k2", c.k2, -kMaxRadialTerm, kMaxRadialTerm, ""},
      {"p1", c.p1, -kMaxTangentialTerm, kMaxTangentialTerm, ""},
      {"p2", c.p2, -kMaxTangentialTerm, kMaxTangentialTerm, ""},
      {"k3", c.k3, -kMaxRadialTerm, kMaxRadialTerm, ""},
      {"reprojection_error_px", c.reprojection_error_px, 0, kMaxFileReprojectionErrorPx, "px"},
      {"square size", c.square_mm, 0, kMaxSquareMm, "mm", Range::kAboveLow},
      {"plane_px_per_m", c.plane_px_per_m.value_or(1), 0, kMaxPlanePxPerM, "px/m",
       Range::kAboveLow}};
  return first_impossible(values);
}

std::string implausible_calibration_fit(const CameraCalibration& c) {
  std::string why;
  char text[200];
  const double fov_deg = horizontal_fov_deg(c);
  if (fov_deg < kMinPlausibleFovDeg || fov_deg > kMaxPlausibleFovDeg) {
    std::snprintf(text, sizeof text,
                  "fx %.0f px on a %d px wide image is a %.0f-degree field of view (a camera "
                  "beside a treadmill sees %.0f to %.0f degrees)",
                  c.fx, c.width_px, fov_deg, kMinPlausibleFovDeg, kMaxPlausibleFovDeg);
    why = text;
  }
  const struct {
    const char* name;
    double value, limit;
  } terms[] = {
      {"k1", c.k1, kMaxPlausibleK1}, {"k2", c.k2, kMaxPlausibleK2}, {"k3", c.k3, kMaxPlausibleK3}};
  for (const auto& t : terms) {
    if (std::abs(t.value) <= t.limit) continue;
    std::snprintf(text, sizeof text, "%s %.1f is beyond +-%.0f", t.name, t.value, t.limit);
    why += (why.empty() ? "" : ", ") + std::string(text);
  }
  return why;
}

std::string format_calibration(const CameraCalibration& c) {
  // Each number in its shortest form that reads back to the same double:
  // a fixed number of decimals would round a possible value (a 0.00001 mm
  // square, fy at exactly fx / 2) into an impossible one, and the file
  // `calibrate` wrote would then be refused by `analyze`.
  std::string out = std::string(kMagic) + "\n";
  const auto line = [&out](const char* key, std::initializer_list<double> values) {
    out += key;
    for (double v : values) {
      char buf[32];
      const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
      out += ' ';
      out.append(buf, end);
    }
    out += '\n';
  };
  line("image_size", {double(c.width_px), double(c.height_px)});
  line("camera_matrix", {c.fx, c.fy, c.cx, c.cy});
  line("distortion", {c.k1, c.k2, c.p1, c.p2, c.k3});
  line("reprojection_error_px", {c.reprojection_error_px});
  line("views", {double(c.views)});
  line("board", {double(c.board_cols), double(c.board_rows), c.square_mm});
  if (c.plane_px_per_m) line("plane_px_per_m", {*c.plane_px_per_m});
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
    if (it == arity.end())
      return corrupt(name, ("unknown entry '" + printable_excerpt(key) + "'").c_str());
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
  // Checked as read: a double beyond int's range is undefined to cast.
  const auto counts = count_bounds(values["image_size"][0], values["image_size"][1],
                                   values["views"][0], values["board"][0], values["board"][1]);
  if (const std::string why = first_impossible(counts); !why.empty())
    return corrupt(name, why.c_str());
  CameraCalibration c;
  // Whole numbers within int's range now (count_bounds): the casts are exact.
  c.width_px = static_cast<int>(values["image_size"][0]);
  c.height_px = static_cast<int>(values["image_size"][1]);
  c.views = static_cast<int>(values["views"][0]);
  c.board_cols = static_cast<int>(values["board"][0]);
  c.board_rows = static_cast<int>(values["board"][1]);
  const auto& k = values["camera_matrix"];
  c.fx = k[0], c.fy = k[1], c.cx = k[2], c.cy = k[3];
  const auto& d = values["distortion"];
  c.k1 = d[0], c.k2 = d[1], c.p1 = d[2], c.p2 = d[3], c.k3 = d[4];
  c.reprojection_error_px = values["reprojection_error_px"][0];
  c.square_mm = values["board"][2];
  if (values.count("plane_px_per_m")) c.plane_px_per_m = values["plane_px_per_m"][0];
  if (const std::string why = impossible_calibration_value(c); !why.empty())
    return corrupt(name, why.c_str());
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
