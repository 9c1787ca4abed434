#include "algo/body/model_text_format.hpp"

#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace stridecam {
namespace {

constexpr std::string_view kMagic = "stridecam-body-model";

class Writer {
 public:
  explicit Writer(std::span<char> out) : out_(out) {}
  [[gnu::format(printf, 2, 3)]] void put(const char* format, ...) {
    if (overflow_) return;
    va_list args;
    va_start(args, format);
    const int n = std::vsnprintf(out_.data() + used_, out_.size() - used_, format, args);
    va_end(args);
    if (n < 0 || static_cast<std::size_t>(n) >= out_.size() - used_) {
      overflow_ = true;
      return;
    }
    used_ += static_cast<std::size_t>(n);
  }
  bool overflow() const { return overflow_; }
  std::size_t used() const { return used_; }

 private:
  std::span<char> out_;
  std::size_t used_ = 0;
  bool overflow_ = false;
};

// Splits a line into whitespace-separated tokens without allocating.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : rest_(line) {}
  bool next(std::string_view* token) {
    const std::size_t start = rest_.find_first_not_of(" \t\r");
    if (start == std::string_view::npos) return false;
    rest_.remove_prefix(start);
    const std::size_t end = rest_.find_first_of(" \t\r");
    *token = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end);
    return true;
  }
  bool next_float(float* value) {
    std::string_view t;
    if (!next(&t)) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), *value);
    return r.ec == std::errc() && r.ptr == t.data() + t.size();
  }
  bool next_int(int* value) {
    std::string_view t;
    if (!next(&t)) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), *value);
    return r.ec == std::errc() && r.ptr == t.data() + t.size();
  }
  bool at_end() {
    std::string_view t;
    return !next(&t);
  }

 private:
  std::string_view rest_;
};

int find_segment(std::string_view name) {
  for (int i = 0; i < kBodySegmentCount; ++i) {
    if (name == segment_name(static_cast<BodySegment>(i))) return i;
  }
  return -1;
}

int find_landmark(std::string_view name) {
  for (int i = 0; i < kLandmarkCount; ++i) {
    if (name == landmark_name(static_cast<Landmark>(i))) return i;
  }
  return -1;
}

Status line_error(int line_number, const char* what) {
  return Status::error(StatusCode::kDataLoss, "body model line %d: %s", line_number, what);
}

}  // namespace

Result<std::size_t> format_body_model(const BodyModel& model, std::span<char> out) {
  Writer w(out);
  w.put("%.*s 1\n", static_cast<int>(kMagic.size()), kMagic.data());
  w.put("size %d %d\n", model.width_px, model.height_px);
  w.put("facing %s\n", model.facing == Facing::kRight ? "right" : "left");
  for (int i = 0; i < kLandmarkCount; ++i) {
    w.put("landmark %s %.3f %.3f\n", landmark_name(static_cast<Landmark>(i)),
          static_cast<double>(model.landmarks[i].x), static_cast<double>(model.landmarks[i].y));
  }
  for (int s = 0; s < kBodySegmentCount; ++s) {
    const SegmentShape& shape = model.shapes[s];
    for (int p = 0; p < shape.polygon_count; ++p) {
      const ConvexPolygon& polygon = shape.polygons[p];
      w.put("polygon %s %d", segment_name(static_cast<BodySegment>(s)), polygon.count);
      for (int v = 0; v < polygon.count; ++v) {
        w.put(" %.3f %.3f", static_cast<double>(polygon.vertices[v].x),
              static_cast<double>(polygon.vertices[v].y));
      }
      w.put("\n");
    }
  }
  if (w.overflow()) {
    return Status::error(StatusCode::kResourceExhausted, "body model text exceeds %zu bytes",
                         out.size());
  }
  return w.used();
}

Result<BodyModel> parse_body_model(std::string_view text, bool require_polygons) {
  BodyModel model;
  bool seen_magic = false;
  bool seen_size = false;
  bool seen_landmark[kLandmarkCount] = {};
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
    ++line_number;
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    Tokens tokens(line);
    std::string_view key;
    if (!tokens.next(&key)) continue;
    if (!seen_magic) {
      int version = 0;
      if (key != kMagic || !tokens.next_int(&version) || version != 1) {
        return line_error(line_number, "not a 'stridecam-body-model 1' file");
      }
      seen_magic = true;
    } else if (key == "size") {
      if (!tokens.next_int(&model.width_px) || !tokens.next_int(&model.height_px) ||
          model.width_px <= 0 || model.height_px <= 0) {
        return line_error(line_number, "size needs two positive integers");
      }
      seen_size = true;
    } else if (key == "facing") {
      std::string_view f;
      if (!tokens.next(&f) || (f != "right" && f != "left")) {
        return line_error(line_number, "facing must be right or left");
      }
      model.facing = f == "right" ? Facing::kRight : Facing::kLeft;
    } else if (key == "landmark") {
      std::string_view name;
      int index = -1;
      if (!tokens.next(&name) || (index = find_landmark(name)) < 0) {
        return line_error(line_number, "unknown landmark name");
      }
      if (!tokens.next_float(&model.landmarks[index].x) ||
          !tokens.next_float(&model.landmarks[index].y)) {
        return line_error(line_number, "landmark needs x and y");
      }
      seen_landmark[index] = true;
    } else if (key == "polygon") {
      std::string_view name;
      int segment = -1;
      if (!tokens.next(&name) || (segment = find_segment(name)) < 0) {
        return line_error(line_number, "unknown segment name");
      }
      SegmentShape& shape = model.shapes[segment];
      if (shape.polygon_count >= SegmentShape::kMaxPolygons) {
        return line_error(line_number, "more than 3 polygons for one segment");
      }
      ConvexPolygon& polygon = shape.polygons[shape.polygon_count++];
      if (!tokens.next_int(&polygon.count) || polygon.count < 3 ||
          polygon.count > ConvexPolygon::kMaxVertices) {
        return line_error(line_number, "a polygon needs 3..10 vertices");
      }
      for (int v = 0; v < polygon.count; ++v) {
        if (!tokens.next_float(&polygon.vertices[v].x) ||
            !tokens.next_float(&polygon.vertices[v].y)) {
          return line_error(line_number, "polygon has fewer coordinates than vertices");
        }
      }
      if (polygon_area_px2(polygon) < 0) {
        for (int i = 0, j = polygon.count - 1; i < j; ++i, --j) {
          const Point2f t = polygon.vertices[i];
          polygon.vertices[i] = polygon.vertices[j];
          polygon.vertices[j] = t;
        }
      }
    } else {
      return line_error(line_number, "unknown keyword");
    }
    if (!tokens.at_end()) return line_error(line_number, "unexpected text at the end");
  }
  if (!seen_magic || !seen_size) {
    return Status::error(StatusCode::kDataLoss, "body model: missing header or size line");
  }
  for (int i = 0; i < kLandmarkCount; ++i) {
    if (!seen_landmark[i]) {
      return Status::error(StatusCode::kDataLoss, "body model: landmark '%s' missing",
                           landmark_name(static_cast<Landmark>(i)));
    }
  }
  if (require_polygons && !is_well_formed(model)) {
    return Status::error(StatusCode::kDataLoss, "body model: every segment needs a convex polygon");
  }
  return model;
}

}  // namespace stridecam
