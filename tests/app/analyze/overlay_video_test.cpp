// --overlay: a video of the model drawn on the input, frame for frame.
#include "app/analyze/overlay_video.hpp"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

#include "app/analyze/gait_outputs.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"
#include "tests/app/analyze/mocap_frames.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

void write_grey_y4m(const std::string& path, int frames, int fps) {
  std::ofstream out(path, std::ios::binary);
  out << "YUV4MPEG2 W320 H240 F" << fps << ":1 Ip A1:1 C420jpeg\n";
  const std::string y(320 * 240, '\x60'), uv(320 * 240 / 2, '\x80');
  for (int f = 0; f < frames; ++f)
    out << "FRAME\n" << y << uv;
}

TEST(OverlayVideo, OneOutputFramePerInputFrameWithTheModelDrawn) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  const std::string dir = testing::fresh_test_dir("overlay_video");
  const auto clip = testing::mocap_clip(0, 2);
  write_grey_y4m(dir + "/in.y4m", static_cast<int>(clip.frames.size()), 150);
  AnalysisScene scene;
  scene.fps = clip.fps;
  const OverlayRequest overlay{dir + "/in.y4m", 0, dir + "/overlay.mp4"};
  auto r = write_gait_outputs(clip.frames, scene, dir + "/", overlay);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  cv::VideoCapture cap(dir + "/overlay.mp4");
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)),
            static_cast<int>(clip.frames.size()));
  cv::Mat first;
  ASSERT_TRUE(cap.read(first));
  cv::Mat channels[3];
  cv::split(first, channels);
  // Grey input: any colour is the drawn model (red right leg, blue left leg).
  cv::Mat red = channels[2] > channels[0] + 40, blue = channels[0] > channels[2] + 40;
  EXPECT_GT(cv::countNonZero(red), 50);
  EXPECT_GT(cv::countNonZero(blue), 50);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos);
}

TEST(OverlayVideo, AnUnwritablePathFailsTheRun) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  const std::string dir = testing::fresh_test_dir("overlay_video_bad");
  const auto clip = testing::mocap_clip(0, 2);
  write_grey_y4m(dir + "/in.y4m", static_cast<int>(clip.frames.size()), 150);
  AnalysisScene scene;
  scene.fps = clip.fps;
  auto r = write_gait_outputs(clip.frames, scene, dir,
                              {dir + "/in.y4m", 0, dir + "/no/such/dir/overlay.mp4"});
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("overlay"), std::string::npos) << r.status().message();
  EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json"));
}

}  // namespace
}  // namespace stridecam
