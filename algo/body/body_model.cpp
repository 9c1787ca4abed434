#include "algo/body/body_model.hpp"

#include "algo/core/check.hpp"

namespace stridecam {

int parent_segment(BodySegment segment) {
  switch (segment) {
    case BodySegment::kTrunk:
      return -1;
    case BodySegment::kPelvis:
      return index_of(BodySegment::kTrunk);
    case BodySegment::kRightThigh:
    case BodySegment::kLeftThigh:
      return index_of(BodySegment::kPelvis);
    case BodySegment::kRightShank:
      return index_of(BodySegment::kRightThigh);
    case BodySegment::kLeftShank:
      return index_of(BodySegment::kLeftThigh);
    case BodySegment::kRightFoot:
      return index_of(BodySegment::kRightShank);
    case BodySegment::kLeftFoot:
      return index_of(BodySegment::kLeftShank);
  }
  return -1;
}

Landmark pivot_landmark(BodySegment segment) {
  switch (segment) {
    case BodySegment::kTrunk:
    case BodySegment::kPelvis:
      return Landmark::kLumbosacral;
    case BodySegment::kRightThigh:
      return Landmark::kRightHip;
    case BodySegment::kLeftThigh:
      return Landmark::kLeftHip;
    case BodySegment::kRightShank:
      return Landmark::kRightKnee;
    case BodySegment::kLeftShank:
      return Landmark::kLeftKnee;
    case BodySegment::kRightFoot:
      return Landmark::kRightAnkle;
    case BodySegment::kLeftFoot:
      return Landmark::kLeftAnkle;
  }
  return Landmark::kLumbosacral;
}

BodySegment landmark_owner(Landmark landmark) {
  switch (landmark) {
    case Landmark::kNeck:
    case Landmark::kLumbosacral:
      return BodySegment::kTrunk;
    case Landmark::kRightHip:
    case Landmark::kLeftHip:
      return BodySegment::kPelvis;
    case Landmark::kRightKnee:
      return BodySegment::kRightThigh;
    case Landmark::kLeftKnee:
      return BodySegment::kLeftThigh;
    case Landmark::kRightAnkle:
      return BodySegment::kRightShank;
    case Landmark::kLeftAnkle:
      return BodySegment::kLeftShank;
    case Landmark::kRightHeel:
    case Landmark::kRightToe:
      return BodySegment::kRightFoot;
    case Landmark::kLeftHeel:
    case Landmark::kLeftToe:
      return BodySegment::kLeftFoot;
  }
  return BodySegment::kTrunk;
}

const char* segment_name(BodySegment segment) {
  static constexpr const char* kNames[kBodySegmentCount] = {
      "trunk", "pelvis", "r_thigh", "l_thigh", "r_shank", "l_shank", "r_foot", "l_foot"};
  return kNames[index_of(segment)];
}

const char* landmark_name(Landmark landmark) {
  static constexpr const char* kNames[kLandmarkCount] = {
      "neck",    "lumbosacral", "r_hip",  "l_hip",  "r_knee", "l_knee",
      "r_ankle", "l_ankle",     "r_heel", "l_heel", "r_toe",  "l_toe"};
  return kNames[index_of(landmark)];
}

float polygon_area_px2(const ConvexPolygon& polygon) {
  // Shoelace in image coordinates (y down).
  float twice_area = 0;
  for (int i = 0; i < polygon.count; ++i) {
    const Point2f& a = polygon.vertices[i];
    const Point2f& b = polygon.vertices[(i + 1) % polygon.count];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return 0.5F * twice_area;
}

namespace {

Point2f polygon_centroid(const ConvexPolygon& polygon) {
  float cx = 0;
  float cy = 0;
  float twice_area = 0;
  for (int i = 0; i < polygon.count; ++i) {
    const Point2f& a = polygon.vertices[i];
    const Point2f& b = polygon.vertices[(i + 1) % polygon.count];
    const float cross = a.x * b.y - b.x * a.y;
    twice_area += cross;
    cx += (a.x + b.x) * cross;
    cy += (a.y + b.y) * cross;
  }
  if (twice_area == 0) return polygon.vertices[0];
  return {cx / (3.0F * twice_area), cy / (3.0F * twice_area)};
}

bool is_convex_ccw(const ConvexPolygon& polygon) {
  if (polygon.count < 3 || polygon.count > ConvexPolygon::kMaxVertices) return false;
  for (int i = 0; i < polygon.count; ++i) {
    const Point2f& a = polygon.vertices[i];
    const Point2f& b = polygon.vertices[(i + 1) % polygon.count];
    const Point2f& c = polygon.vertices[(i + 2) % polygon.count];
    const float cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (cross < 0) return false;
  }
  return polygon_area_px2(polygon) > 0;
}

template <typename Fn>
BodyModel map_points(const BodyModel& model, Fn fn) {
  BodyModel out = model;
  for (SegmentShape& shape : out.shapes) {
    for (int p = 0; p < shape.polygon_count; ++p) {
      ConvexPolygon& polygon = shape.polygons[p];
      for (int v = 0; v < polygon.count; ++v)
        polygon.vertices[v] = fn(polygon.vertices[v]);
    }
  }
  for (Point2f& l : out.landmarks)
    l = fn(l);
  return out;
}

}  // namespace

Point2f trunk_centroid(const BodyModel& model) {
  const SegmentShape& shape = model.shapes[index_of(BodySegment::kTrunk)];
  float sx = 0;
  float sy = 0;
  float area = 0;
  for (int p = 0; p < shape.polygon_count; ++p) {
    const float a = polygon_area_px2(shape.polygons[p]);
    const Point2f c = polygon_centroid(shape.polygons[p]);
    sx += a * c.x;
    sy += a * c.y;
    area += a;
  }
  STRIDECAM_CHECK(area > 0);
  return {sx / area, sy / area};
}

bool is_well_formed(const BodyModel& model) {
  if (model.width_px <= 0 || model.height_px <= 0) return false;
  for (const SegmentShape& shape : model.shapes) {
    if (shape.polygon_count < 1 || shape.polygon_count > SegmentShape::kMaxPolygons) return false;
    for (int p = 0; p < shape.polygon_count; ++p) {
      if (!is_convex_ccw(shape.polygons[p])) return false;
    }
  }
  return true;
}

BodyModel scaled(const BodyModel& model, float factor, int width_px, int height_px) {
  BodyModel out = map_points(model, [factor](Point2f p) {
    return Point2f{p.x * factor, p.y * factor};
  });
  out.width_px = width_px;
  out.height_px = height_px;
  return out;
}

BodyModel translated(const BodyModel& model, float dx_px, float dy_px) {
  return map_points(model, [dx_px, dy_px](Point2f p) { return Point2f{p.x + dx_px, p.y + dy_px}; });
}

BodyModel mirrored(const BodyModel& model, float axis_x) {
  BodyModel out = map_points(model, [axis_x](Point2f p) { return Point2f{2 * axis_x - p.x, p.y}; });
  // A reflection flips the sign of the area: reverse the vertex order.
  for (SegmentShape& shape : out.shapes) {
    for (int p = 0; p < shape.polygon_count; ++p) {
      ConvexPolygon& polygon = shape.polygons[p];
      for (int i = 0, j = polygon.count - 1; i < j; ++i, --j) {
        const Point2f t = polygon.vertices[i];
        polygon.vertices[i] = polygon.vertices[j];
        polygon.vertices[j] = t;
      }
    }
  }
  out.facing = model.facing == Facing::kRight ? Facing::kLeft : Facing::kRight;
  return out;
}

}  // namespace stridecam
