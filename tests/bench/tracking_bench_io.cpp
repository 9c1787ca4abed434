#include "tests/bench/tracking_bench_io.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace stridecam::bench::tracking {

bool next_luma(FrameSource& source, ConstGrayView* luma) {
  Frame frame;
  if (!source.next(frame).is_ok()) return false;
  *luma = frame.luma;
  return true;
}

bool next_frame(FrameSource& source, ConstYuvView* out) {
  Frame frame;
  if (!source.next(frame).is_ok()) return false;
  *out = frame.yuv();
  return true;
}

Status read_angles_csv(const std::filesystem::path& file, std::vector<AngleRow>* rows) {
  std::ifstream in(file);
  if (!in) return Status::error(StatusCode::kNotFound, "cannot open %s", file.c_str());
  std::string line;
  std::getline(in, line);  // header
  rows->clear();
  while (std::getline(in, line)) {
    AngleRow row;
    std::stringstream ss(line);
    std::string cell;
    int column = 0;
    while (std::getline(ss, cell, ',')) {
      if (column == 2) row.valid = cell == "1";
      if (column >= 3 && column < 17 && !cell.empty()) row.value[column - 3] = std::stof(cell);
      ++column;
    }
    rows->push_back(row);
  }
  return Status::ok();
}

namespace {

bool json_number(const std::string& text, const char* key, double* value) {
  const std::string quoted = std::string("\"") + key + "\"";
  const std::size_t at = text.find(quoted);
  if (at == std::string::npos) return false;
  const std::size_t colon = text.find(':', at + quoted.size());
  if (colon == std::string::npos) return false;
  *value = std::strtod(text.c_str() + colon + 1, nullptr);
  return true;
}

}  // namespace

Status read_scene_json(const std::filesystem::path& file, SceneInfo* scene) {
  std::ifstream in(file);
  if (!in) return Status::error(StatusCode::kNotFound, "cannot open %s", file.c_str());
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  double w = 0;
  double h = 0;
  double empty = 0;
  if (!json_number(text, "fps", &scene->fps) || !json_number(text, "width", &w) ||
      !json_number(text, "height", &h)) {
    return Status::error(StatusCode::kDataLoss, "%s lacks fps/width/height", file.c_str());
  }
  scene->width = static_cast<int>(w);
  scene->height = static_cast<int>(h);
  json_number(text, "empty_frames", &empty);
  scene->empty_frames = static_cast<int>(empty);
  json_number(text, "pixels_per_metre", &scene->pixels_per_metre);
  json_number(text, "subject_height_m", &scene->subject_height_m);
  scene->facing_right = text.find("\"facing\": \"left\"") == std::string::npos;
  return Status::ok();
}

void reduce_luma(ConstGrayView in, int factor, GrayView out) {
  const int area = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum = 0;
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* row = in.row(y * factor + dy) + x * factor;
        for (int dx = 0; dx < factor; ++dx)
          sum += row[dx];
      }
      out.at(x, y) = static_cast<std::uint8_t>((sum + area / 2) / area);
    }
  }
}

void reduce_mask(ConstGrayView in, int factor, GrayView out) {
  const int area = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int on = 0;
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* row = in.row(y * factor + dy) + x * factor;
        for (int dx = 0; dx < factor; ++dx)
          on += row[dx] != 0 ? 1 : 0;
      }
      out.at(x, y) = 2 * on >= area ? 255 : 0;
    }
  }
}

}  // namespace stridecam::bench::tracking
