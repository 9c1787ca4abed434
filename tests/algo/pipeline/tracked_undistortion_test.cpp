// analyze --calibration: tracked joints move to their undistorted positions
// and the angles follow the contract's axes between them.
#include "algo/pipeline/tracked_undistortion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "algo/track/contract_angles.hpp"

namespace stridecam {
namespace {

// A strong barrel lens on a 640x360 image: about 10 px at the corners' half way.
CameraCalibration wide_lens() {
  CameraCalibration c;
  c.width_px = 640;
  c.height_px = 360;
  c.fx = c.fy = 320;
  c.cx = 320;
  c.cy = 180;
  c.k1 = -0.22;
  c.k2 = 0.04;
  c.p1 = 2e-4;
  return c;
}

// A runner in mid-stride, low and left in the image where the lens bends most.
std::array<PixelPoint, kJointCount> undistorted_joints() {
  std::array<PixelPoint, kJointCount> p{};
  auto set = [&p](Joint j, float x, float y) { p[static_cast<int>(j)] = {x, y}; };
  set(Joint::kNeck, 95, 120);
  set(Joint::kLumbosacral, 88, 205);
  set(Joint::kRightHip, 92, 220);
  set(Joint::kLeftHip, 90, 221);
  set(Joint::kRightKnee, 130, 270);
  set(Joint::kLeftKnee, 70, 275);
  set(Joint::kRightAnkle, 125, 330);
  set(Joint::kLeftAnkle, 30, 300);
  set(Joint::kRightHeel, 112, 345);
  set(Joint::kLeftHeel, 22, 290);
  set(Joint::kRightToe, 150, 347);
  set(Joint::kLeftToe, 20, 330);
  return p;
}

float largest_difference(const SegmentAngles& a, const SegmentAngles& b) {
  float d = std::max(std::abs(a.trunk_deg - b.trunk_deg), std::abs(a.pelvis_deg - b.pelvis_deg));
  for (int s = 0; s < 2; ++s) {
    d = std::max({d, std::abs(a.thigh_deg[s] - b.thigh_deg[s]),
                  std::abs(a.shank_deg[s] - b.shank_deg[s]),
                  std::abs(a.foot_deg[s] - b.foot_deg[s])});
  }
  return d;
}

TrackedFrame as_the_lens_recorded(const CameraCalibration& lens, Facing facing) {
  TrackedFrame f;
  f.valid = true;
  f.joints_px = undistorted_joints();
  for (PixelPoint& p : f.joints_px)
    p = distorted_point(lens, p);
  f.angles = contract_segment_angles(f.joints_px, facing, true);
  return f;
}

TEST(TrackedUndistortion, JointsAndAnglesAreThoseOfTheUndistortedImage) {
  const CameraCalibration lens = wide_lens();
  for (const Facing facing : {Facing::kRight, Facing::kLeft}) {
    TrackedFrame f = as_the_lens_recorded(lens, facing);
    const SegmentAngles recorded = f.angles;
    const SegmentAngles truth = contract_segment_angles(undistorted_joints(), facing, true);
    ASSERT_GT(largest_difference(recorded, truth), 1.0F) << "the lens must matter here";
    undistort_tracked_frames(lens, facing, {&f, 1});
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_NEAR(f.joints_px[j].x, undistorted_joints()[j].x, 0.01) << j;
      EXPECT_NEAR(f.joints_px[j].y, undistorted_joints()[j].y, 0.01) << j;
    }
    EXPECT_LT(largest_difference(f.angles, truth), 0.01F);
  }
}

TEST(TrackedUndistortion, AnglesKeepTheirUnwrapping) {
  // A foot angle carried past the contract's range (continuity in time) stays there.
  const CameraCalibration lens = wide_lens();
  TrackedFrame f = as_the_lens_recorded(lens, Facing::kRight);
  f.angles.foot_deg[kRight] += 360.0F;
  const float expected =
      contract_segment_angles(undistorted_joints(), Facing::kRight, true).foot_deg[kRight] + 360.0F;
  undistort_tracked_frames(lens, Facing::kRight, {&f, 1});
  EXPECT_NEAR(f.angles.foot_deg[kRight], expected, 0.01);
}

TEST(TrackedUndistortion, UntrackedFramesStayAsTheyAre) {
  TrackedFrame f;
  f.joints_px[0] = {10, 10};
  undistort_tracked_frames(wide_lens(), Facing::kRight, {&f, 1});
  EXPECT_EQ(f.joints_px[0].x, 10);
  EXPECT_EQ(f.joints_px[0].y, 10);
}

TEST(TrackedUndistortion, ACalibrationForAnotherImageSizeIsRefused) {
  EXPECT_TRUE(check_calibration_fits(wide_lens(), 640, 360).is_ok());
  const Status s = check_calibration_fits(wide_lens(), 1280, 720);
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("640x360"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("1280x720"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace stridecam
