// The hand-labelled route and its PGM container. Runs once at start-up, so
// it may use the heap (std::vector) — it is never in the frame loop.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "algo/body/model_text_format.hpp"

namespace stridecam {
namespace {

float cross(const Point2f& o, const Point2f& a, const Point2f& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain; returns the hull in positive-area order (image y down).
std::vector<Point2f> convex_hull(std::vector<Point2f> points) {
  std::sort(points.begin(), points.end(), [](const Point2f& a, const Point2f& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  if (points.size() < 3) return points;
  std::vector<Point2f> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point2f& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0)
      --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Drops the vertex whose removal loses the least area until `max_vertices` remain.
void reduce_vertices(std::vector<Point2f>* hull, std::size_t max_vertices) {
  while (hull->size() > max_vertices) {
    std::size_t best = 0;
    float best_loss = 0;
    const std::size_t n = hull->size();
    for (std::size_t i = 0; i < n; ++i) {
      const float loss =
          std::abs(cross((*hull)[(i + n - 1) % n], (*hull)[i], (*hull)[(i + 1) % n]));
      if (i == 0 || loss < best_loss) {
        best = i;
        best_loss = loss;
      }
    }
    hull->erase(hull->begin() + static_cast<std::ptrdiff_t>(best));
  }
}

bool skip_pgm_space(std::span<const std::uint8_t> bytes, std::size_t* pos) {
  while (*pos < bytes.size()) {
    const std::uint8_t c = bytes[*pos];
    if (c == '#') {
      while (*pos < bytes.size() && bytes[*pos] != '\n')
        ++*pos;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++*pos;
    } else {
      return true;
    }
  }
  return false;
}

bool read_pgm_int(std::span<const std::uint8_t> bytes, std::size_t* pos, int* value) {
  if (!skip_pgm_space(bytes, pos)) return false;
  const char* begin = reinterpret_cast<const char*>(bytes.data()) + *pos;
  const char* end = reinterpret_cast<const char*>(bytes.data()) + bytes.size();
  const auto r = std::from_chars(begin, end, *value);
  if (r.ec != std::errc()) return false;
  *pos += static_cast<std::size_t>(r.ptr - begin);
  return true;
}

}  // namespace

Result<ConstGrayView> view_pgm(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] != '5') {
    return Status::error(StatusCode::kDataLoss, "label image is not a binary PGM (P5)");
  }
  std::size_t pos = 2;
  int width = 0;
  int height = 0;
  int maxval = 0;
  if (!read_pgm_int(bytes, &pos, &width) || !read_pgm_int(bytes, &pos, &height) ||
      !read_pgm_int(bytes, &pos, &maxval) || width <= 0 || height <= 0 || maxval <= 0 ||
      maxval > 255) {
    return Status::error(StatusCode::kDataLoss, "label image has a bad PGM header");
  }
  ++pos;  // the single whitespace after maxval
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (pos > bytes.size() || bytes.size() - pos < pixels) {
    return Status::error(StatusCode::kDataLoss, "label image is truncated");
  }
  return ConstGrayView{bytes.data() + pos, width, height, width};
}

Result<BodyModel> body_model_from_labels(ConstGrayView labels, std::string_view landmarks_text) {
  Result<BodyModel> parsed = parse_body_model(landmarks_text, /*require_polygons=*/false);
  if (!parsed) return parsed.status();
  BodyModel model = parsed.value();
  if (!labels.same_size(model.width_px, model.height_px)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "label image is %dx%d but the landmarks file says %dx%d", labels.width,
                         labels.height, model.width_px, model.height_px);
  }
  for (int s = 0; s < kBodySegmentCount; ++s) {
    const int label = s + 1;
    std::vector<Point2f> corners;
    for (int y = 0; y < labels.height; ++y) {
      int first = -1;
      int last = -1;
      for (int x = 0; x < labels.width; ++x) {
        if (labels.at(x, y) != label) continue;
        if (first < 0) first = x;
        last = x;
      }
      if (first < 0) continue;
      const auto fy = static_cast<float>(y);
      corners.push_back({static_cast<float>(first), fy});
      corners.push_back({static_cast<float>(first), fy + 1});
      corners.push_back({static_cast<float>(last + 1), fy});
      corners.push_back({static_cast<float>(last + 1), fy + 1});
    }
    std::vector<Point2f> hull = convex_hull(std::move(corners));
    if (hull.size() < 3) {
      return Status::error(StatusCode::kInvalidArgument, "label image has no pixels for %s (%d)",
                           segment_name(static_cast<BodySegment>(s)), label);
    }
    reduce_vertices(&hull, ConvexPolygon::kMaxVertices);
    SegmentShape& shape = model.shapes[s];
    shape = {};
    shape.polygon_count = 1;
    shape.polygons[0].count = static_cast<int>(hull.size());
    std::copy(hull.begin(), hull.end(), shape.polygons[0].vertices.begin());
  }
  if (!is_well_formed(model)) {
    return Status::error(StatusCode::kInvalidArgument, "label image gives a degenerate segment");
  }
  return model;
}

}  // namespace stridecam
