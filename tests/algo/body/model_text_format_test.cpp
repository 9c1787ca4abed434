#include "algo/body/model_text_format.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "algo/body/proportional_model.hpp"

namespace stridecam {
namespace {

BodyModel sample_model() {
  ProportionalModelSpec spec;
  spec.stature_px = 110;
  spec.facing = Facing::kLeft;
  spec.floor_below_hip_px = {150.25F, 171.5F};
  spec.width_px = 320;
  spec.height_px = 180;
  return proportional_body_model(spec);
}

std::string format(const BodyModel& m) {
  std::vector<char> buffer(kBodyModelTextCapacity);
  Result<std::size_t> n = format_body_model(m, buffer);
  EXPECT_TRUE(n.is_ok()) << n.status().message();
  return std::string(buffer.data(), n.is_ok() ? n.value() : 0);
}

TEST(ModelTextFormat, RoundTripsWithinPrintedPrecision) {
  const BodyModel m = sample_model();
  const std::string text = format(m);
  Result<BodyModel> back = parse_body_model(text);
  ASSERT_TRUE(back.is_ok()) << back.status().message();
  EXPECT_EQ(back->width_px, 320);
  EXPECT_EQ(back->height_px, 180);
  EXPECT_EQ(back->facing, Facing::kLeft);
  for (int i = 0; i < kLandmarkCount; ++i) {
    EXPECT_NEAR(back->landmarks[i].x, m.landmarks[i].x, 6e-4F);
    EXPECT_NEAR(back->landmarks[i].y, m.landmarks[i].y, 6e-4F);
  }
  for (int s = 0; s < kBodySegmentCount; ++s) {
    ASSERT_EQ(back->shapes[s].polygon_count, m.shapes[s].polygon_count);
    for (int p = 0; p < m.shapes[s].polygon_count; ++p) {
      const ConvexPolygon& a = m.shapes[s].polygons[p];
      const ConvexPolygon& b = back->shapes[s].polygons[p];
      ASSERT_EQ(a.count, b.count);
      for (int v = 0; v < a.count; ++v)
        EXPECT_NEAR(a.vertices[v].x, b.vertices[v].x, 6e-4F);
    }
  }
  // And the text is stable: formatting the parsed model gives the same text.
  EXPECT_EQ(format(back.value()), text);
}

TEST(ModelTextFormat, RejectsBrokenFilesWithTheLine) {
  const std::string good = format(sample_model());
  EXPECT_FALSE(parse_body_model("hello 1\n").is_ok());
  std::string no_knee = good;
  no_knee.erase(
      no_knee.find("landmark r_knee"),
      no_knee.find('\n', no_knee.find("landmark r_knee")) - no_knee.find("landmark r_knee") + 1);
  Result<BodyModel> r = parse_body_model(no_knee);
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("r_knee"), std::string_view::npos);
  Result<BodyModel> bad = parse_body_model(good + "polygon r_foot 3 1 2 3\n");
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("line"), std::string_view::npos);
  EXPECT_FALSE(parse_body_model(good + "wings 2\n").is_ok());
}

TEST(ModelTextFormat, OverflowIsAnErrorNotATruncation) {
  std::vector<char> small(64);
  EXPECT_EQ(format_body_model(sample_model(), small).status().code(),
            StatusCode::kResourceExhausted);
}

TEST(LabelledModel, ConvexHullsOfLabelsAndGivenJoints) {
  // A tiny label image: eight stacked rectangles, label = segment number.
  const int w = 40;
  const int h = 80;
  std::string pgm = "P5\n# labels\n40 80\n255\n";
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w * h), 0);
  for (int s = 0; s < kBodySegmentCount; ++s) {
    for (int y = s * 10; y < s * 10 + 8; ++y) {
      for (int x = 5 + s; x < 20 + s; ++x)
        pixels[static_cast<std::size_t>(y * w + x)] = static_cast<std::uint8_t>(s + 1);
    }
  }
  std::vector<std::uint8_t> bytes(pgm.begin(), pgm.end());
  bytes.insert(bytes.end(), pixels.begin(), pixels.end());
  Result<ConstGrayView> view = view_pgm(bytes);
  ASSERT_TRUE(view.is_ok()) << view.status().message();
  EXPECT_EQ(view->width, 40);
  EXPECT_EQ(view->at(5, 0), 1);

  std::string landmarks = "stridecam-body-model 1\nsize 40 80\nfacing right\n";
  for (int i = 0; i < kLandmarkCount; ++i) {
    landmarks += std::string("landmark ") + landmark_name(static_cast<Landmark>(i)) + " 10 " +
                 std::to_string(i * 6) + "\n";
  }
  Result<BodyModel> m = body_model_from_labels(view.value(), landmarks);
  ASSERT_TRUE(m.is_ok()) << m.status().message();
  // Segment 3 (r_thigh, label 3) covers x 7..21 (pixel edges 7..22), y 20..27.
  const ConvexPolygon& thigh = m->shapes[index_of(BodySegment::kRightThigh)].polygons[0];
  EXPECT_NEAR(polygon_area_px2(thigh), 15.0F * 8.0F, 1e-3F);
  EXPECT_FLOAT_EQ(landmark(m.value(), Landmark::kRightKnee).y, 24.0F);

  std::vector<std::uint8_t> truncated(bytes.begin(), bytes.begin() + 100);
  EXPECT_FALSE(view_pgm(truncated).is_ok());
}

}  // namespace
}  // namespace stridecam
