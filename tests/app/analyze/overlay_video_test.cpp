// --overlay: a video of the model drawn on the input, frame for frame.
#include "app/analyze/overlay_video.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

#include "algo/pipeline/tracked_undistortion.hpp"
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

// Two seconds of RBDS001's markers as tracked frames, and a grey clip as long.
struct OverlayInput {
  std::string dir;
  testing::MocapClip clip;
  AnalysisScene scene;
};

OverlayInput overlay_input(const std::string& name) {
  OverlayInput in{testing::fresh_test_dir(name), testing::mocap_clip(0, 2), {}};
  write_grey_y4m(in.dir + "/in.y4m", static_cast<int>(in.clip.frames.size()), 150);
  in.scene.fps = in.clip.fps;
  return in;
}

TEST(OverlayVideo, OneOutputFramePerInputFrameWithTheModelDrawn) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  const auto& [dir, clip, scene] = overlay_input("overlay_video");
  const OverlayRequest overlay{dir + "/in.y4m", 0, dir + "/overlay.mp4", {}};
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

// Centre of the red (right leg) pixels of an overlay's first frame.
cv::Point2d red_centre(const std::string& path) {
  cv::VideoCapture cap(path);
  cv::Mat first;
  if (!cap.read(first)) return {-1, -1};
  cv::Mat channels[3];
  cv::split(first, channels);
  // Red, and not the belt line's orange (whose green exceeds its blue).
  const cv::Mat red = (channels[2] > channels[0] + 40) & (channels[1] < channels[0] + 30);
  const cv::Moments m = cv::moments(red, true);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

TEST(OverlayVideo, WithALensTheModelIsDrawnWhereTheLensImagedIt) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  const auto& [dir, clip, scene] = overlay_input("overlay_video_lens");
  CameraCalibration lens;
  lens.width_px = 320;
  lens.height_px = 240;
  lens.fx = lens.fy = 160;
  lens.cx = 100;  // off centre, so the lens moves the leg some 14 px
  lens.cy = 60;
  lens.k1 = -0.1;
  for (const bool with_lens : {false, true}) {
    const OverlayRequest overlay{dir + "/in.y4m", 0, dir + (with_lens ? "/lens.mp4" : "/plain.mp4"),
                                 with_lens ? std::optional(lens) : std::nullopt};
    ASSERT_TRUE(write_gait_outputs(clip.frames, scene, dir + "/", overlay).is_ok());
  }
  // The right leg's joints, as measured and where the lens put them.
  cv::Point2d measured(0, 0), imaged(0, 0);
  const Joint leg[] = {Joint::kRightHip, Joint::kRightKnee, Joint::kRightAnkle, Joint::kRightHeel,
                       Joint::kRightToe};
  for (const Joint j : leg) {
    const PixelPoint p = clip.frames[0].joint(j), d = distorted_point(lens, p);
    measured += cv::Point2d(p.x, p.y) / 5.0;
    imaged += cv::Point2d(d.x, d.y) / 5.0;
  }
  const cv::Point2d shift = imaged - measured;
  ASSERT_GT(cv::norm(shift), 4.0) << "the lens must move the leg visibly";
  const cv::Point2d drawn_shift = red_centre(dir + "/lens.mp4") - red_centre(dir + "/plain.mp4");
  EXPECT_LT(cv::norm(drawn_shift - shift), 0.35 * cv::norm(shift))
      << "drawn " << drawn_shift << " expected " << shift;
}

TEST(OverlayVideo, AnUnwritablePathFailsTheRun) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  const auto& [dir, clip, scene] = overlay_input("overlay_video_bad");
  auto r = write_gait_outputs(clip.frames, scene, dir,
                              {dir + "/in.y4m", 0, dir + "/no/such/dir/overlay.mp4", {}});
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("overlay"), std::string::npos) << r.status().message();
  EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json"));
}

}  // namespace
}  // namespace stridecam
