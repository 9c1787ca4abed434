#include "algo/gait/far_leg_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace stridecam {
namespace {

constexpr double kRad = 3.14159265358979323846 / 180.0;

// A leg drawn from its hip: thigh 40 px, shank 38 px, foot 20 px, the heel
// 6 px behind and 4 px across the ankle along the foot (image y down).
void draw_leg(TrackedFrame& f, int side, float sign, PixelPoint hip, float thigh_deg,
              float shank_deg, float foot_deg) {
  const auto dir = [sign](float deg) {
    return PixelPoint{static_cast<float>(sign * std::sin(deg * kRad)),
                      static_cast<float>(std::cos(deg * kRad))};
  };
  const auto at = [side](Joint right) {
    return static_cast<Joint>(static_cast<int>(right) + side);
  };
  const PixelPoint t = dir(thigh_deg), s = dir(shank_deg), a = dir(foot_deg);
  const PixelPoint across{-a.y, a.x};
  const PixelPoint knee{hip.x + 40 * t.x, hip.y + 40 * t.y};
  const PixelPoint ankle{knee.x + 38 * s.x, knee.y + 38 * s.y};
  const PixelPoint heel{ankle.x - 6 * a.x + 4 * across.x, ankle.y - 6 * a.y + 4 * across.y};
  f.joint(at(Joint::kRightHip)) = hip;
  f.joint(at(Joint::kRightKnee)) = knee;
  f.joint(at(Joint::kRightAnkle)) = ankle;
  f.joint(at(Joint::kRightHeel)) = heel;
  f.joint(at(Joint::kRightToe)) = {heel.x + 20 * a.x, heel.y + 20 * a.y};
  f.angles.thigh_deg[side] = thigh_deg;
  f.angles.shank_deg[side] = shank_deg;
  f.angles.foot_deg[side] = foot_deg;
}

std::vector<TrackedFrame> running(int frames, float sign) {
  std::vector<TrackedFrame> out(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) {
    TrackedFrame& f = out[static_cast<std::size_t>(i)];
    f.valid = true;
    const float w = static_cast<float>(i) * 0.1F;
    for (int side = 0; side < 2; ++side) {
      const float p = w + static_cast<float>(side) * 3.14159F;
      draw_leg(f, side, sign, {100.0F + static_cast<float>(side), 50}, 20 * std::sin(p),
               20 * std::sin(p) - 30 - 20 * std::cos(p), 90 + 15 * std::sin(p));
    }
  }
  return out;
}

void expect_same(const PixelPoint& a, const PixelPoint& b) {
  EXPECT_NEAR(a.x, b.x, 0.01);
  EXPECT_NEAR(a.y, b.y, 0.01);
}

TEST(FarLegPose, TheRepairedFramesFarLegIsDrawnFromItsHipByItsAngles) {
  for (const Facing facing : {Facing::kRight, Facing::kLeft}) {
    const float sign = facing == Facing::kRight ? 1.0F : -1.0F;
    const Side near = facing == Facing::kRight ? kRight : kLeft;
    const int far = 1 - near;
    const std::vector<TrackedFrame> truth = running(60, sign);
    std::vector<TrackedFrame> frames = truth;
    std::vector<std::uint8_t> repaired(frames.size(), 0);
    for (std::size_t i = 20; i < 30; ++i) {  // the far leg's landmarks lost, its angles repaired
      repaired[i] = 1;
      for (Joint j : {Joint::kRightKnee, Joint::kRightAnkle, Joint::kRightHeel, Joint::kRightToe})
        frames[i].joint(static_cast<Joint>(static_cast<int>(j) + far)) = {0, 0};
    }
    frames[5].joint(Joint::kRightKnee) = {7, 7};  // a tracked frame stays as it is
    EXPECT_EQ(pose_far_leg(frames, repaired, near, facing), 10);
    for (std::size_t i = 20; i < 30; ++i)
      for (int j = 0; j < kJointCount; ++j)
        expect_same(frames[i].joints_px[static_cast<std::size_t>(j)],
                    truth[i].joints_px[static_cast<std::size_t>(j)]);
    expect_same(frames[5].joint(Joint::kRightKnee), {7, 7});
  }
}

TEST(FarLegPose, TooFewTrackedFramesToMeasureTheLegPoseNothing) {
  std::vector<TrackedFrame> frames = running(12, 1.0F);
  std::vector<std::uint8_t> repaired(frames.size(), 1);
  repaired[0] = repaired[1] = 0;  // 2 frames left as tracked, fewer than kMinMeasuredFrames
  frames[5].joint(Joint::kLeftKnee) = {0, 0};
  EXPECT_EQ(pose_far_leg(frames, repaired, kRight, Facing::kRight), 0);
  expect_same(frames[5].joint(Joint::kLeftKnee), {0, 0});
  std::vector<std::uint8_t> wrong_size(3, 1);
  EXPECT_EQ(pose_far_leg(frames, wrong_size, kRight, Facing::kRight), 0);
}

}  // namespace
}  // namespace stridecam
