// The eight-segment body model of the paper (Ferryanto et al. 2022, section
// 2.3): (1) head + trunk + arms, (2) pelvis, (3/4) right/left thigh, (5/6)
// right/left shank, (7/8) right/left foot, joined at the lumbosacral, hip,
// knee and ankle joints. Each segment's shape is a union of a few convex
// polygons in image pixels of its reference pose; the model is a fixed-size
// value (no heap), so copying or scaling it never allocates.
#pragma once

#include <array>
#include <cstdint>

namespace stridecam {

struct Point2f {
  float x = 0;
  float y = 0;
};

enum class BodySegment : std::uint8_t {
  kTrunk = 0,  // head, trunk and arms
  kPelvis,
  kRightThigh,
  kLeftThigh,
  kRightShank,
  kLeftShank,
  kRightFoot,
  kLeftFoot,
};
inline constexpr int kBodySegmentCount = 8;

// Joints (pivots of the distal segment) and the landmarks the contract's
// angle axes need (neck, heel, toe).
enum class Landmark : std::uint8_t {
  kNeck = 0,
  kLumbosacral,
  kRightHip,
  kLeftHip,
  kRightKnee,
  kLeftKnee,
  kRightAnkle,
  kLeftAnkle,
  kRightHeel,
  kLeftHeel,
  kRightToe,
  kLeftToe,
};
inline constexpr int kLandmarkCount = 12;

enum class Facing : std::uint8_t { kRight = 0, kLeft = 1 };
// The facing a user asks for (--facing, the tracker's configuration); with
// kAuto the tracker decides, and reports a Facing.
enum class FacingChoice : std::uint8_t { kAuto, kRight, kLeft };

struct ConvexPolygon {
  static constexpr int kMaxVertices = 10;
  int count = 0;
  std::array<Point2f, kMaxVertices> vertices{};  // positive shoelace area in image coordinates
};

struct SegmentShape {
  static constexpr int kMaxPolygons = 3;
  int polygon_count = 0;
  std::array<ConvexPolygon, kMaxPolygons> polygons{};
};

struct BodyModel {
  int width_px = 0;  // the processing resolution the coordinates are in
  int height_px = 0;
  Facing facing = Facing::kRight;  // the way the toes point in the reference pose
  std::array<SegmentShape, kBodySegmentCount> shapes{};
  std::array<Point2f, kLandmarkCount> landmarks{};  // reference pose, pixels
};

// The kinematic chain: which segment a segment hangs from, the landmark it
// rotates about (the trunk rotates about its own centroid instead), and the
// segment that carries each landmark.
int parent_segment(BodySegment segment);       // -1 for the trunk
Landmark pivot_landmark(BodySegment segment);  // undefined for the trunk
BodySegment landmark_owner(Landmark landmark);
const char* segment_name(BodySegment segment);  // "trunk", "r_thigh", ...
const char* landmark_name(Landmark landmark);   // "neck", "r_knee", ...

inline constexpr int index_of(BodySegment s) {
  return static_cast<int>(s);
}
inline constexpr int index_of(Landmark l) {
  return static_cast<int>(l);
}
inline const Point2f& landmark(const BodyModel& m, Landmark l) {
  return m.landmarks[index_of(l)];
}

// Area-weighted centroid of the trunk's polygons: the trunk's pivot (eq. 1).
Point2f trunk_centroid(const BodyModel& model);
float polygon_area_px2(const ConvexPolygon& polygon);

// True when every segment has a polygon of >= 3 vertices, each convex with a
// positive shoelace area in image coordinates, and the size is positive.
bool is_well_formed(const BodyModel& model);

// Coordinates multiplied by `factor` (the model of another processing size).
BodyModel scaled(const BodyModel& model, float factor, int width_px, int height_px);
// Mirror image about the vertical line x = axis_x (the runner facing the other way).
BodyModel mirrored(const BodyModel& model, float axis_x);
// Shifted by (dx, dy) pixels.
BodyModel translated(const BodyModel& model, float dx_px, float dy_px);

}  // namespace stridecam
