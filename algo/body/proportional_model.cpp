#include "algo/body/proportional_model.hpp"

#include <initializer_list>

namespace stridecam {
namespace {

// Body frame: x forward, y up, units of stature, origin on the barefoot floor
// below the hip joint (Winter's heights); the shoe's sole is kShoeStack lower
// and stands on the image's floor.
struct BodyPoint {
  float forward;
  float up;
};

class ModelBuilder {
 public:
  explicit ModelBuilder(const ProportionalModelSpec& spec) : spec_(spec) {
    model_.width_px = spec.width_px;
    model_.height_px = spec.height_px;
    model_.facing = spec.facing;
  }

  Point2f to_image(BodyPoint p) const {
    const float sign = spec_.facing == Facing::kRight ? 1.0F : -1.0F;
    return {spec_.floor_below_hip_px.x + sign * p.forward * spec_.stature_px,
            spec_.floor_below_hip_px.y - (p.up + kShoeStack) * spec_.stature_px};
  }

  void add_polygon(BodySegment segment, std::initializer_list<BodyPoint> points) {
    SegmentShape& shape = model_.shapes[index_of(segment)];
    ConvexPolygon& polygon = shape.polygons[shape.polygon_count++];
    for (const BodyPoint& p : points)
      polygon.vertices[polygon.count++] = to_image(p);
    if (polygon_area_px2(polygon) < 0) {
      for (int i = 0, j = polygon.count - 1; i < j; ++i, --j) {
        const Point2f t = polygon.vertices[i];
        polygon.vertices[i] = polygon.vertices[j];
        polygon.vertices[j] = t;
      }
    }
  }

  void set_landmark(Landmark l, BodyPoint p) { model_.landmarks[index_of(l)] = to_image(p); }

  BodyModel take() const { return model_; }

 private:
  ProportionalModelSpec spec_;
  BodyModel model_;
};

// Winter's heights (fractions of stature).
constexpr float kHipUp = 0.530F;
constexpr float kKneeUp = 0.285F;
constexpr float kAnkleUp = 0.039F;
// Shod foot: the shoe is longer than Winter's barefoot 0.152 H and its heel
// counter reaches further behind the ankle.
constexpr float kShoeLength = 0.158F;
constexpr float kHeelBehindAnkle = 0.048F;
constexpr float kShoulderUp = 0.818F;
constexpr float kNeckUp = 0.870F;  // base of the head, at chin height

void add_leg(ModelBuilder& b, float d, BodySegment thigh, BodySegment shank, BodySegment foot) {
  // Thigh: from just above the hip (overlapping the pelvis) to just below the
  // knee, tapering from the buttock/groin depth to the knee depth.
  b.add_polygon(thigh, {{0.050F * d, kHipUp + 0.030F},
                        {0.053F * d, kHipUp - 0.060F},
                        {0.030F * d, kKneeUp - 0.010F},
                        {-0.028F * d, kKneeUp - 0.010F},
                        {-0.045F * d, kHipUp - 0.080F},
                        {-0.048F * d, kHipUp + 0.030F}});
  // Shank: knee to ankle with the calf bulge behind.
  b.add_polygon(shank, {{0.029F * d, kKneeUp + 0.015F},
                        {0.019F * d, kAnkleUp},
                        {-0.017F * d, kAnkleUp},
                        {-0.037F * d, kKneeUp - 0.070F},
                        {-0.032F * d, kKneeUp + 0.015F}});
  // Shoe: sole kShoeStack below the barefoot floor, low at the toe, up to
  // the ankle at the heel.
  const float heel = -kHeelBehindAnkle;
  const float toe = heel + kShoeLength;
  const float sole = -kShoeStack;
  b.add_polygon(foot, {{heel, sole},
                       {toe, sole},
                       {toe, sole + 0.015F},
                       {0.035F, sole + 0.052F},
                       {0.0F, sole + 0.064F},
                       {-0.028F, sole + 0.062F},
                       {heel, sole + 0.040F}});
}

}  // namespace

BodyModel proportional_body_model(const ProportionalModelSpec& spec) {
  ModelBuilder b(spec);
  const float t = spec.trunk_depth_scale;
  const float d = spec.limb_depth_scale;

  // Trunk (with the arms held beside it) and head.
  b.add_polygon(BodySegment::kTrunk, {{-0.070F * t, 0.590F},
                                      {0.060F * t, 0.590F},
                                      {0.075F * t, 0.700F},
                                      {0.065F * t, kShoulderUp},
                                      {0.025F * t, kShoulderUp + 0.025F},
                                      {-0.045F * t, kShoulderUp + 0.025F},
                                      {-0.070F * t, kShoulderUp - 0.020F},
                                      {-0.075F * t, 0.700F}});
  b.add_polygon(BodySegment::kTrunk, {{-0.030F, kShoulderUp + 0.010F},
                                      {0.030F, kShoulderUp + 0.010F},
                                      {0.070F, 0.915F},
                                      {0.060F, 0.975F},
                                      {0.015F, 1.000F},
                                      {-0.035F, 0.995F},
                                      {-0.062F, 0.950F},
                                      {-0.058F, 0.890F}});
  // Pelvis: buttocks behind, belly in front, from the thigh tops to the iliac crest.
  b.add_polygon(BodySegment::kPelvis, {{-0.078F * t, kHipUp - 0.035F},
                                       {0.058F * t, kHipUp - 0.025F},
                                       {0.062F * t, 0.625F},
                                       {-0.070F * t, 0.625F}});
  add_leg(b, d, BodySegment::kRightThigh, BodySegment::kRightShank, BodySegment::kRightFoot);
  add_leg(b, d, BodySegment::kLeftThigh, BodySegment::kLeftShank, BodySegment::kLeftFoot);

  b.set_landmark(Landmark::kNeck, {0.0F, kNeckUp});
  b.set_landmark(Landmark::kLumbosacral, {-0.035F, 0.590F});
  for (const Landmark hip : {Landmark::kRightHip, Landmark::kLeftHip})
    b.set_landmark(hip, {0, kHipUp});
  for (const Landmark knee : {Landmark::kRightKnee, Landmark::kLeftKnee}) {
    b.set_landmark(knee, {0, kKneeUp});
  }
  for (const Landmark ankle : {Landmark::kRightAnkle, Landmark::kLeftAnkle}) {
    b.set_landmark(ankle, {0, kAnkleUp});
  }
  for (const Landmark heel : {Landmark::kRightHeel, Landmark::kLeftHeel}) {
    b.set_landmark(heel, {-kHeelBehindAnkle, -kShoeStack});
  }
  for (const Landmark toe : {Landmark::kRightToe, Landmark::kLeftToe}) {
    b.set_landmark(toe, {-kHeelBehindAnkle + kShoeLength, -kShoeStack});
  }
  return b.take();
}

float model_stature_px(const BodyModel& model) {
  const float neck_y = landmark(model, Landmark::kNeck).y;
  const float heel_y = landmark(model, Landmark::kRightHeel).y;
  const float dy = heel_y - neck_y;
  return (dy < 0 ? -dy : dy) / kNeckAboveSole;
}

}  // namespace stridecam
