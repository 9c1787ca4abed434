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

// What a body model file has said so far.
struct ModelParse {
  BodyModel model;
  bool seen_magic = false;
  bool seen_size = false;
  bool seen_landmark[kLandmarkCount] = {};
};

// Each line parser: nullptr, or what is wrong with the line.
const char* parse_size(Tokens& tokens, ModelParse& parse) {
  BodyModel& model = parse.model;
  if (!tokens.next_int(&model.width_px) || !tokens.next_int(&model.height_px) ||
      model.width_px <= 0 || model.height_px <= 0) {
    return "size needs two positive integers";
  }
  parse.seen_size = true;
  return nullptr;
}

const char* parse_facing(Tokens& tokens, BodyModel& model) {
  std::string_view f;
  if (!tokens.next(&f) || (f != "right" && f != "left")) return "facing must be right or left";
  model.facing = f == "right" ? Facing::kRight : Facing::kLeft;
  return nullptr;
}

const char* parse_landmark(Tokens& tokens, ModelParse& parse) {
  std::string_view name;
  int index = -1;
  if (!tokens.next(&name) || (index = find_landmark(name)) < 0) return "unknown landmark name";
  Point2f& p = parse.model.landmarks[index];
  if (!tokens.next_float(&p.x) || !tokens.next_float(&p.y)) return "landmark needs x and y";
  parse.seen_landmark[index] = true;
  return nullptr;
}

// Its vertices counter-clockwise (a positive area), whichever way they came.
void orient(ConvexPolygon& polygon) {
  if (!(polygon_area_px2(polygon) < 0)) return;
  for (int i = 0, j = polygon.count - 1; i < j; ++i, --j) {
    const Point2f t = polygon.vertices[i];
    polygon.vertices[i] = polygon.vertices[j];
    polygon.vertices[j] = t;
  }
}

const char* parse_polygon(Tokens& tokens, BodyModel& model) {
  std::string_view name;
  int segment = -1;
  if (!tokens.next(&name) || (segment = find_segment(name)) < 0) return "unknown segment name";
  SegmentShape& shape = model.shapes[segment];
  if (shape.polygon_count >= SegmentShape::kMaxPolygons) {
    return "more than 3 polygons for one segment";
  }
  ConvexPolygon& polygon = shape.polygons[shape.polygon_count++];
  if (!tokens.next_int(&polygon.count) || polygon.count < 3 ||
      polygon.count > ConvexPolygon::kMaxVertices) {
    return "a polygon needs 3..10 vertices";
  }
  for (int v = 0; v < polygon.count; ++v) {
    if (!tokens.next_float(&polygon.vertices[v].x) || !tokens.next_float(&polygon.vertices[v].y))
      return "polygon has fewer coordinates than vertices";
  }
  orient(polygon);
  return nullptr;
}

// One line, its keyword already read; the first must be the magic line.
const char* parse_line(std::string_view key, Tokens& tokens, ModelParse& parse) {
  if (!parse.seen_magic) {
    int version = 0;
    if (key != kMagic || !tokens.next_int(&version) || version != 1)
      return "not a 'stridecam-body-model 1' file";
    parse.seen_magic = true;
    return nullptr;
  }
  if (key == "size") return parse_size(tokens, parse);
  if (key == "facing") return parse_facing(tokens, parse.model);
  if (key == "landmark") return parse_landmark(tokens, parse);
  if (key == "polygon") return parse_polygon(tokens, parse.model);
  return "unknown keyword";
}

Status check_complete(const ModelParse& parse, bool require_polygons) {
  if (!parse.seen_magic || !parse.seen_size) {
    return Status::error(StatusCode::kDataLoss, "body model: missing header or size line");
  }
  for (int i = 0; i < kLandmarkCount; ++i) {
    if (!parse.seen_landmark[i]) {
      return Status::error(StatusCode::kDataLoss, "body model: landmark '%s' missing",
                           landmark_name(static_cast<Landmark>(i)));
    }
  }
  if (require_polygons && !is_well_formed(parse.model)) {
    return Status::error(StatusCode::kDataLoss, "body model: every segment needs a convex polygon");
  }
  return Status::ok();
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
  ModelParse parse;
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
    if (const char* error = parse_line(key, tokens, parse)) return line_error(line_number, error);
    if (!tokens.at_end()) return line_error(line_number, "unexpected text at the end");
  }
  STRIDECAM_RETURN_IF_ERROR(check_complete(parse, require_polygons));
  return parse.model;
}

}  // namespace stridecam
