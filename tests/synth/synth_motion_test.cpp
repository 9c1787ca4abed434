// Motion sources and their preparation: the 2D-trajectory CSV round trip, a
// BVH clip with known joint angles, the seamless loop, the synthesised arms.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/pearson.hpp"
#include "tests/synth/angles.hpp"
#include "tests/synth/loop.hpp"
#include "tests/synth/motion.hpp"
#include "tests/synth/test_support.hpp"

namespace stridecam::synth {
namespace {

Motion fukuchi() {
  testing::require_data();
  Motion m;
  EXPECT_TRUE(load_fukuchi_trial(testing::data_dir(), &m));
  EXPECT_TRUE(prepare_motion(&m));
  return m;
}

TEST(SynthMotion, CsvRoundTripKeepsPointsAndForcePlateEvents) {
  const Motion m = fukuchi();
  const auto dir = testing::tmp_dir("csv");
  ASSERT_TRUE(save_motion_csv(m, dir / "motion.csv"));
  Motion back;
  ASSERT_TRUE(load_motion(dir / "motion.csv", &back));
  ASSERT_TRUE(prepare_motion(&back));
  ASSERT_EQ(back.frames.size(), m.frames.size());
  EXPECT_NEAR(back.rate_hz, 150.0, 1e-6);
  EXPECT_TRUE(back.events_from_force_plate);
  EXPECT_DOUBLE_EQ(back.belt_speed_mps, 3.5);
  ASSERT_EQ(back.events.size(), m.events.size());
  for (std::size_t i = 0; i < m.events.size(); ++i)
    EXPECT_NEAR(back.events[i].time_s, m.events[i].time_s, 1e-6);
  for (std::size_t i = 0; i < m.frames.size(); i += 13)
    for (int p = 0; p < kNumPoints; ++p)
      EXPECT_LT((back.frames[i][p] - m.frames[i][p]).norm(), 1e-5);
}

TEST(SynthMotion, FukuchiJointsAreAnatomicallyPlaced) {
  const Motion m = fukuchi();
  double thigh = 0, shank = 0, ankle_height = 0;
  int stance = 0;
  for (const PointSet& p : m.frames) {
    thigh += (p[kRKnee] - p[kRHip]).norm();
    shank += (p[kRAnkle] - p[kRKnee]).norm();
    if (p[kRToe].y() < 0.03 && p[kRHeel].y() < 0.06) ankle_height += p[kRAnkle].y(), ++stance;
  }
  const double n = static_cast<double>(m.frames.size());
  EXPECT_NEAR(thigh / n, 0.42, 0.05);  // 181 cm: ~0.23 H projected
  EXPECT_NEAR(shank / n, 0.43, 0.05);
  ASSERT_GT(stance, 100);
  EXPECT_NEAR(ankle_height / stance, 0.12, 0.04);  // ankle above the sole in stance
}

TEST(SynthMotion, LoopIsSeamless) {
  const Motion m = fukuchi();
  MotionLoop loop;
  ASSERT_TRUE(loop.configure(&m));
  EXPECT_GT(loop.period_s(), 25.0);
  const double dt = 1.0 / 240.0;
  double worst_inside = 0, worst_seam = 0;
  for (double t = 1.0; t < 1.0 + 5.0; t += dt)
    for (int p = 0; p < kNumLegPoints; ++p)
      worst_inside = std::max(worst_inside, (loop.sample(t + dt)[p] - loop.sample(t)[p]).norm());
  for (double t = loop.period_s() - 0.3; t < loop.period_s() + 0.3; t += dt)
    for (int p = 0; p < kNumLegPoints; ++p)
      worst_seam = std::max(worst_seam, (loop.sample(t + dt)[p] - loop.sample(t)[p]).norm());
  EXPECT_LT(worst_seam, 1.2 * worst_inside);
  const auto ev = loop.events_between(0.0, 2 * loop.period_s());
  ASSERT_FALSE(ev.empty());
  EXPECT_TRUE(ev.front().side == kRight && ev.front().foot_strike);
  EXPECT_NEAR(ev.front().time_s, 0.0, 1e-12);
}

TEST(SynthMotion, ArmsSwingInCounterPhaseToTheLegs) {
  const Motion m = fukuchi();
  std::vector<double> r_arm, l_arm, r_thigh, trunk;
  for (const PointSet& p : m.frames) {
    const Eigen::Vector2d ua = p[kRElbow] - p[kRShoulder], la = p[kLElbow] - p[kLShoulder];
    r_arm.push_back(std::atan2(ua.x(), -ua.y()));
    l_arm.push_back(std::atan2(la.x(), -la.y()));
    const Angles a = compute_angles(p);
    r_thigh.push_back(a[kRThigh]);
    trunk.push_back(a[kTrunk]);
  }
  EXPECT_LT(stridecam::testing::pearson_r(r_arm, r_thigh), -0.8);
  EXPECT_GT(stridecam::testing::pearson_r(l_arm, r_thigh), 0.8);
  const auto [lo, hi] = std::minmax_element(trunk.begin(), trunk.end());
  EXPECT_GT(*lo, 3.0);  // a forward lean that oscillates a little
  EXPECT_LT(*hi, 11.0);
  EXPECT_GT(*hi - *lo, 2.0);
}

// A minimal overground BVH in centimetres: hips moving forward at 3 m/s, legs
// driven by sines with known knee flexion, no arms (they get synthesised).
std::string synthetic_bvh(int frames, double fps, std::vector<double>* knee_r) {
  std::string s =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n";
  for (const char* side : {"Right", "Left"}) {
    const double z = side[0] == 'R' ? 9 : -9;
    s +=
        std::string(" JOINT ") + side + "UpLeg\n {\n  OFFSET 0 -5 " + std::to_string(z) +
        "\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  JOINT " + side +
        "Leg\n  {\n   OFFSET 0 -43 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   JOINT " +
        side +
        "Foot\n   {\n    OFFSET 0 -43 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT " +
        side +
        "ToeBase\n    {\n     OFFSET 14 -6 0\n     CHANNELS 3 Zrotation Xrotation Yrotation\n"
        "     End Site\n     {\n      OFFSET 5 0 0\n     }\n    }\n   }\n  }\n }\n";
  }
  s += "}\nMOTION\nFrames: " + std::to_string(frames) +
       "\nFrame Time: " + std::to_string(1.0 / fps) + "\n";
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps, w = 2 * M_PI * 1.4 * t;
    char line[512];
    std::string row;
    std::snprintf(line, sizeof line, "%.4f %.4f 0 0 0 0", 300.0 * t, 95.0 + 3 * std::cos(2 * w));
    row += line;
    for (int side = 0; side < 2; ++side) {
      const double ph = w + side * M_PI;
      const double thigh = 30 * std::sin(ph);      // + = knee ahead
      const double knee = 45 - 40 * std::cos(ph);  // flexion 5..85
      if (side == 0) knee_r->push_back(knee);
      // Z rotation turns -Y towards +X: + moves the distal end forward.
      std::snprintf(line, sizeof line, " %.4f 0 0 %.4f 0 0 %.4f 0 0 0 0 0", thigh, -knee,
                    knee - thigh);
      row += line;
    }
    s += row + "\n";
  }
  return s;
}

TEST(SynthMotion, BvhIsProjectedScaledAndTreatedAsTreadmill) {
  std::vector<double> knee;
  const auto dir = testing::tmp_dir("bvh");
  {
    std::ofstream out(dir / "run.bvh");
    out << synthetic_bvh(600, 120.0, &knee);
  }
  Motion m;
  ASSERT_TRUE(load_motion(dir / "run.bvh", &m));
  ASSERT_EQ(m.frames.size(), 600u);
  EXPECT_NEAR(m.rate_hz, 120.0, 0.01);
  EXPECT_FALSE(m.has_upper_body);
  for (std::size_t i = 0; i < m.frames.size(); i += 17)
    EXPECT_NEAR(compute_angles(m.frames[i])[kRKneeJoint], knee[i], 1e-3);  // file has 4 decimals
  EXPECT_NEAR((m.frames[0][kRKnee] - m.frames[0][kRHip]).norm(), 0.43, 1e-6);  // cm -> m
  ASSERT_TRUE(prepare_motion(&m));
  EXPECT_NEAR(m.belt_speed_mps, 3.0, 0.05);  // the removed forward velocity
  EXPECT_TRUE(m.has_upper_body);
  int strikes = 0;
  for (const GaitEvent& e : m.events)
    strikes += e.side == kRight && e.foot_strike;
  EXPECT_GE(strikes, 5);
  double drift = 0;
  for (const PointSet& p : m.frames)
    drift = std::max(drift, std::fabs(0.5 * (p[kRHip].x() + p[kLHip].x())));
  EXPECT_LT(drift, 0.05);  // stays on the treadmill
  auto o = scenario_by_name("quick");
  o->seconds = 3.0;
  o->motion = dir / "run.bvh";
  EXPECT_TRUE(generate_clip(o.value(), dir / "clip"));
}

}  // namespace
}  // namespace stridecam::synth
