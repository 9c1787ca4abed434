// --background IMAGE as the segmenter gets it: a colour picture with its
// Cb/Cr at 4:2:0 size, a grey one luma-only, the luma as it always was read.
#include "app/analyze/background_image.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "tests/support/bt601_chroma.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

using testing::cb_of;
using testing::cr_of;

TEST(BackgroundImage, AColourPictureGivesItsCbCrAtHalfSize) {
  constexpr int kWidth = 12, kHeight = 7;                        // odd height: chroma rounds up
  cv::Mat bgr(kHeight, kWidth, CV_8UC3, cv::Scalar(200, 0, 0));  // blue
  bgr(cv::Rect(0, 0, kWidth / 2, kHeight)).setTo(cv::Scalar(0, 0, 200));  // red left half
  const std::string path = testing::fresh_test_dir("background_colour") + "/empty.png";
  ASSERT_TRUE(cv::imwrite(path, bgr));

  BackgroundImage image;
  ASSERT_TRUE(image.read(path).is_ok());
  const ConstYuvView frame = image.frame();
  const cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
  ASSERT_TRUE(frame.y.same_size(kWidth, kHeight));
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      ASSERT_EQ(frame.y.at(x, y), gray.at<std::uint8_t>(y, x));
  ASSERT_TRUE(frame.has_chroma());
  EXPECT_TRUE(frame.u.same_size(6, 4));
  EXPECT_TRUE(frame.v.same_size(6, 4));
  for (int y = 0; y < 4; ++y) {
    EXPECT_EQ(frame.u.at(0, y), cb_of(0, 0, 200));
    EXPECT_EQ(frame.v.at(0, y), cr_of(0, 0, 200));
    EXPECT_EQ(frame.u.at(5, y), cb_of(200, 0, 0));
    EXPECT_EQ(frame.v.at(5, y), cr_of(200, 0, 0));
  }
}

TEST(BackgroundImage, AGreyPictureIsLumaOnly) {
  cv::Mat grey(6, 8, CV_8UC1);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x)
      grey.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(20 * y + x);
  const std::string path = testing::fresh_test_dir("background_grey") + "/empty.png";
  ASSERT_TRUE(cv::imwrite(path, grey));

  BackgroundImage image;
  ASSERT_TRUE(image.read(path).is_ok());
  const ConstYuvView frame = image.frame();
  ASSERT_TRUE(frame.y.same_size(8, 6));
  EXPECT_EQ(frame.y.at(7, 5), 107);
  EXPECT_FALSE(frame.has_chroma());
  EXPECT_TRUE(frame.u.empty());
  EXPECT_TRUE(frame.v.empty());
}

TEST(BackgroundImage, AnUnreadableFileIsDataLoss) {
  const std::string path = testing::fresh_test_dir("background_bad") + "/missing.png";
  BackgroundImage image;
  EXPECT_EQ(image.read(path).code(), StatusCode::kDataLoss);
}

}  // namespace
}  // namespace stridecam
