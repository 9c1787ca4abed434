// Output files of generate_clip(): formats, determinism, facing, frame rates,
// masks against joints, lens distortion, bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/synth/test_support.hpp"

namespace stridecam::synth {
namespace {

using testing::csv_rows;
using testing::slurp;

ClipOptions quick(double seconds) {
  auto o = scenario_by_name("quick");
  EXPECT_TRUE(o);
  o->seconds = seconds;
  return o.value();
}

TEST(SynthClip, ScenarioTableHoldsTheNamedSet) {
  for (const char* n : {"nominal", "low-contrast", "lighting-drift", "facing-left", "60fps",
                        "1080p-wide", "long-presence"}) {
    const auto o = scenario_by_name(n);
    ASSERT_TRUE(o) << n;
    EXPECT_TRUE(validate_options(o.value())) << n;
  }
  const ClipOptions nominal = scenario_by_name("nominal").value();
  EXPECT_EQ(nominal.width, 640);
  EXPECT_EQ(nominal.height, 360);
  EXPECT_DOUBLE_EQ(nominal.fps, 120.0);
  EXPECT_DOUBLE_EQ(scenario_by_name("long-presence")->seconds, 600.0);
  EXPECT_FALSE(scenario_by_name("no-such-scenario"));
}

TEST(SynthClip, BadOptionsAreRefusedWithAReason) {
  ClipOptions o;
  o.width = 100;
  Status s = validate_options(o);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("100x360"), std::string_view::npos);
  o = ClipOptions{};
  o.fps = 30;
  EXPECT_FALSE(validate_options(o));
  o = ClipOptions{};
  o.motion = "/nonexistent/motion.bvh";
  EXPECT_EQ(generate_clip(o, testing::tmp_dir("bad")).code(), StatusCode::kNotFound);
}

TEST(SynthClip, Y4mVideoAndMasksHaveTheAgreedLayout) {
  testing::require_data();
  const ClipOptions o = quick(3.0);
  const auto dir = testing::tmp_dir("layout");
  ASSERT_TRUE(generate_clip(o, dir));
  const std::string video = slurp(dir / "video.y4m"), masks = slurp(dir / "masks.y4m");
  const std::string vh = "YUV4MPEG2 W320 H240 F60:1 Ip A1:1 C420jpeg\n";
  const std::string mh = "YUV4MPEG2 W320 H240 F60:1 Ip A1:1 Cmono\n";
  ASSERT_EQ(video.compare(0, vh.size(), vh), 0);
  ASSERT_EQ(masks.compare(0, mh.size(), mh), 0);
  const std::size_t frames = 180, plane = 320 * 240;
  EXPECT_EQ(video.size(), vh.size() + frames * (6 + plane * 3 / 2));
  ASSERT_EQ(masks.size(), mh.size() + frames * (6 + plane));
  const auto joints = csv_rows(dir / "joints.csv");
  ASSERT_EQ(joints.size(), frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const char* m = masks.data() + mh.size() + f * (6 + plane);
    ASSERT_EQ(std::memcmp(m, "FRAME\n", 6), 0);
    const unsigned char* px = reinterpret_cast<const unsigned char*>(m + 6);
    std::size_t on = 0;
    for (std::size_t i = 0; i < plane; ++i) {
      ASSERT_TRUE(px[i] == 0 || px[i] == 255);
      on += px[i] != 0;
    }
    if (f < 120) {  // empty treadmill
      EXPECT_EQ(on, 0u) << f;
      EXPECT_EQ(joints[f][2], "0");
      continue;
    }
    EXPECT_GT(on, plane / 100) << f;
    EXPECT_LT(on, plane / 6) << f;
    // Every joint lies on the mask (columns 3.. are x,y pairs); heel and toe
    // tip are on the sole's edge, so within a pixel of it.
    for (std::size_t c = 3; c + 1 < joints[f].size(); c += 2) {
      const int x = static_cast<int>(std::lround(std::stod(joints[f][c])));
      const int y = static_cast<int>(std::lround(std::stod(joints[f][c + 1])));
      ASSERT_TRUE(x > 0 && x < 319 && y > 0 && y < 239) << "column " << c;
      const bool edge = c == 13 || c == 15 || c == 23 || c == 25;
      int best = px[y * 320 + x];
      for (int dy = -1; edge && dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          best = std::max<int>(best, px[(y + dy) * 320 + x + dx]);
      EXPECT_EQ(best, 255) << "frame " << f << " column " << c;
    }
  }
}

TEST(SynthClip, SameSeedSameBytesOtherSeedOtherNoise) {
  testing::require_data();
  const ClipOptions o = quick(3.0);
  const auto a = testing::tmp_dir("det-a"), b = testing::tmp_dir("det-b"),
             c = testing::tmp_dir("det-c");
  ASSERT_TRUE(generate_clip(o, a));
  ASSERT_TRUE(generate_clip(o, b));
  for (const char* f : {"video.y4m", "masks.y4m", "angles.csv", "events.csv", "joints.csv",
                        "summary.json", "scene.json"})
    EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f;
  ClipOptions other = o;
  other.seed = 99;
  ASSERT_TRUE(generate_clip(other, c));
  EXPECT_FALSE(slurp(a / "video.y4m") == slurp(c / "video.y4m"));
  EXPECT_TRUE(slurp(a / "angles.csv") == slurp(c / "angles.csv"));
}

TEST(SynthClip, FacingMirrorsTheImageNotTheTruth) {
  testing::require_data();
  ClipOptions o = quick(3.0);
  o.write_masks = false;
  const auto r = testing::tmp_dir("face-r"), l = testing::tmp_dir("face-l");
  ASSERT_TRUE(generate_clip(o, r));
  o.facing = Facing::kLeft;
  ASSERT_TRUE(generate_clip(o, l));
  EXPECT_TRUE(slurp(r / "angles.csv") == slurp(l / "angles.csv"));
  std::string header;
  const auto jr = csv_rows(r / "joints.csv", &header), jl = csv_rows(l / "joints.csv");
  // r_heel_x is column 13, r_toe_x 15: the toe is ahead of the heel.
  ASSERT_NE(header.find("r_heel_x,r_heel_y,r_toe_x"), std::string::npos);
  double right = 0, left = 0;
  for (std::size_t f = 120; f < jr.size(); ++f) {
    right += std::stod(jr[f][15]) - std::stod(jr[f][13]);
    left += std::stod(jl[f][15]) - std::stod(jl[f][13]);
  }
  EXPECT_GT(right, 0.0);
  EXPECT_LT(left, 0.0);
}

TEST(SynthClip, FrameRatesResampleTheKinematics) {
  testing::require_data();
  ClipOptions o = quick(3.0);
  o.write_masks = false;
  const auto d60 = testing::tmp_dir("fps60"), d240 = testing::tmp_dir("fps240");
  ASSERT_TRUE(generate_clip(o, d60));
  o.fps = 240;
  ASSERT_TRUE(generate_clip(o, d240));
  const auto a60 = csv_rows(d60 / "angles.csv"), a240 = csv_rows(d240 / "angles.csv");
  ASSERT_EQ(a240.size(), 720u);
  int differ = 0;
  for (std::size_t f = 120; f < 180; ++f) {
    // Same instant, same truth; in between, new poses (no repeated frames).
    EXPECT_NEAR(std::stod(a60[f][13]), std::stod(a240[4 * f][13]), 1e-3);
    differ += a240[4 * f][13] != a240[4 * f + 1][13];
  }
  EXPECT_EQ(differ, 60);
}

TEST(SynthClip, WideLensDistortsJointsTowardsTheCentre) {
  testing::require_data();
  ClipOptions o = quick(2.5);
  const auto flat = testing::tmp_dir("lens-flat"), wide = testing::tmp_dir("lens-wide");
  ASSERT_TRUE(generate_clip(o, flat));
  o.k1 = -0.22;
  o.k2 = 0.04;
  ASSERT_TRUE(generate_clip(o, wide));
  const auto jf = csv_rows(flat / "joints.csv"), jw = csv_rows(wide / "joints.csv");
  const std::string masks = slurp(wide / "masks.y4m");
  const std::size_t header = masks.find('\n') + 1, plane = 320 * 240;
  for (std::size_t f = 120; f < jf.size(); f += 7) {
    for (std::size_t c = 3; c + 1 < jf[f].size(); c += 2) {
      if (c == 13 || c == 15 || c == 23 || c == 25) continue;  // on the sole's edge
      const double xf = std::stod(jf[f][c]) - 160, yf = std::stod(jf[f][c + 1]) - 120;
      const double xw = std::stod(jw[f][c]) - 160, yw = std::stod(jw[f][c + 1]) - 120;
      EXPECT_LE(std::hypot(xw, yw), std::hypot(xf, yf) + 1e-6);  // barrel
      const int x = static_cast<int>(std::lround(xw + 160)),
                y = static_cast<int>(std::lround(yw + 120));
      EXPECT_EQ(static_cast<unsigned char>(masks[header + f * (6 + plane) + 6 + y * 320 + x]), 255);
    }
  }
}

TEST(SynthClip, Mp4IsWrittenThroughOpenCv) {
  testing::require_data();
  ClipOptions o = quick(2.5);
  o.format = VideoFormat::kBoth;
  const auto dir = testing::tmp_dir("mp4");
  ASSERT_TRUE(generate_clip(o, dir));
  EXPECT_GT(std::filesystem::file_size(dir / "video.mp4"), 10000u);
  EXPECT_TRUE(std::filesystem::exists(dir / "video.y4m"));
  const std::string sheet = (dir / "sheet.png").string();
  ASSERT_TRUE(write_contact_sheet(o, sheet));
  EXPECT_GT(std::filesystem::file_size(sheet), 10000u);
}

}  // namespace
}  // namespace stridecam::synth
