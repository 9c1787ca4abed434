// The video reader's planes: luma exactly COLOR_BGR2GRAY (as before chroma
// existed), Cb and Cr at 4:2:0 size with the values of the filmed colours.
#include "drivers/camera/opencv_video_source.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "drivers/camera/bgr_chroma.hpp"
#include "tests/support/bt601_chroma.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

using testing::cb_of;
using testing::cr_of;

// Left half one colour, right half another; the colours change per frame.
cv::Mat two_colour_frame(int width, int height, const cv::Scalar& left, const cv::Scalar& right) {
  cv::Mat bgr(height, width, CV_8UC3, right);
  bgr(cv::Rect(0, 0, width / 2, height)).setTo(left);
  return bgr;
}

const cv::Scalar kColours[][2] = {
    {{0, 0, 200}, {200, 0, 0}},      // red | blue
    {{0, 180, 0}, {40, 120, 220}},   // green | orange
    {{90, 90, 90}, {220, 60, 160}},  // grey | purple
};

TEST(BgrChroma, HalfSizePlanesWithEachColoursCbCr) {
  for (const cv::Size size : {cv::Size(8, 4), cv::Size(7, 5)}) {  // even, and odd (padded)
    SCOPED_TRACE(size.width);
    const cv::Scalar left(0, 0, 200), right(200, 0, 0);
    BgrChroma chroma;
    chroma.convert(two_colour_frame(size.width, size.height, left, right));
    const int cw = (size.width + 1) / 2, ch = (size.height + 1) / 2;
    for (const ConstGrayView plane : {chroma.u(), chroma.v()}) {
      ASSERT_FALSE(plane.empty());
      EXPECT_EQ(plane.width, cw);
      EXPECT_EQ(plane.height, ch);
      EXPECT_GE(plane.stride, cw);
    }
    for (int y = 0; y < ch; ++y) {
      EXPECT_NEAR(chroma.u().at(0, y), cb_of(0, 0, 200), 1);
      EXPECT_NEAR(chroma.v().at(0, y), cr_of(0, 0, 200), 1);
      EXPECT_NEAR(chroma.u().at(cw - 1, y), cb_of(200, 0, 0), 1);
      EXPECT_NEAR(chroma.v().at(cw - 1, y), cr_of(200, 0, 0), 1);
    }
  }
}

TEST(OpenCvVideoSource, GivesGrayLumaAndTheFilmedColoursChroma) {
  constexpr int kWidth = 64, kHeight = 48;
  const std::string path = testing::fresh_test_dir("opencv_video_chroma") + "/colours.mkv";
  {
    // FFV1 is lossless: the file's colours are the ones written.
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30,
                           cv::Size(kWidth, kHeight));
    ASSERT_TRUE(writer.isOpened());
    for (const auto& colours : kColours)
      writer.write(two_colour_frame(kWidth, kHeight, colours[0], colours[1]));
  }
  auto source = OpenCvVideoSource::open(path, 0.0);
  ASSERT_TRUE(source.is_ok()) << source.status().message();
  cv::VideoCapture reference(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(reference.isOpened());
  Frame frame;
  cv::Mat bgr, gray;
  for (const auto& colours : kColours) {
    ASSERT_TRUE((*source)->next(frame).is_ok());
    ASSERT_TRUE(reference.read(bgr));
    // The luma is what analyze always saw: BGR2GRAY, to the bit.
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    ASSERT_TRUE(frame.luma.same_size(kWidth, kHeight));
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        ASSERT_EQ(frame.luma.at(x, y), gray.at<std::uint8_t>(y, x)) << x << "," << y;
    ASSERT_TRUE(frame.yuv().has_chroma());
    for (const ConstGrayView plane : {frame.u, frame.v}) {
      EXPECT_TRUE(plane.same_size(kWidth / 2, kHeight / 2));
      EXPECT_GE(plane.stride, plane.width);
    }
    for (int side = 0; side < 2; ++side) {
      const cv::Scalar& c = colours[side];
      const int b = static_cast<int>(c[0]), g = static_cast<int>(c[1]), r = static_cast<int>(c[2]);
      const int x = side == 0 ? 2 : kWidth / 2 - 3;  // away from the boundary
      for (int y = 0; y < kHeight / 2; ++y) {
        ASSERT_NEAR(frame.u.at(x, y), cb_of(b, g, r), 2) << "Cb side " << side << " row " << y;
        ASSERT_NEAR(frame.v.at(x, y), cr_of(b, g, r), 2) << "Cr side " << side << " row " << y;
      }
    }
  }
  EXPECT_EQ((*source)->next(frame).code(), StatusCode::kEndOfStream);
}

}  // namespace
}  // namespace stridecam
