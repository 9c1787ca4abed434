#include "algo/body/angle_wrap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "algo/body/range_of_motion.hpp"

namespace stridecam {
namespace {

TEST(AngleWrap, LandsInMinus180To180IncludingTheEnds) {
  EXPECT_EQ(wrap_deg(0.0), 0.0);
  EXPECT_EQ(wrap_deg(180.0), 180.0);
  EXPECT_EQ(wrap_deg(-180.0), 180.0);  // the open end reads as the closed one
  EXPECT_EQ(wrap_deg(-179.5), -179.5);
  EXPECT_EQ(wrap_deg(180.5), -179.5);
  EXPECT_EQ(wrap_deg(-540.0), 180.0);
  EXPECT_EQ(wrap_deg(540.0), 180.0);
}

TEST(AngleWrap, RemovesWholeTurns) {
  EXPECT_DOUBLE_EQ(wrap_deg(1166.0), 86.0);  // the foot that spun three turns
  EXPECT_DOUBLE_EQ(wrap_deg(-725.0), -5.0);
  EXPECT_DOUBLE_EQ(wrap_deg(359.0), -1.0);
  EXPECT_FLOAT_EQ(wrap_deg(1166.0F), 86.0F);
  for (int turns = -5; turns <= 5; ++turns) {
    for (double a : {-179.0, -90.0, 0.25, 90.0, 179.75, 180.0}) {
      EXPECT_NEAR(wrap_deg(a + 360.0 * turns), a, 1e-9) << a << " " << turns;
    }
  }
  EXPECT_TRUE(std::isnan(wrap_deg(NAN)));
}

TEST(RangeOfMotion, AcceptsItsEndsAndRefusesBeyondOrNaN) {
  const RangeOfMotion r;
  JointAngles j;
  j.knee_deg[kLeft] = r.knee_max_deg;
  j.ankle_deg[kRight] = r.ankle_min_deg;
  j.hip_deg[kRight] = r.hip_min_deg;
  EXPECT_TRUE(within_range_of_motion(j, r));
  j.knee_deg[kLeft] = r.knee_max_deg + 0.01F;
  EXPECT_FALSE(within_range_of_motion(j, r));
  j.knee_deg[kLeft] = -20;  // bent backwards
  EXPECT_FALSE(within_range_of_motion(j, r));
  j.knee_deg[kLeft] = 30;
  j.ankle_deg[kLeft] = NAN;
  EXPECT_FALSE(within_range_of_motion(j, r));
  j.ankle_deg[kLeft] = 50;  // dorsiflexed past +45
  EXPECT_FALSE(within_range_of_motion(j, r));
}

}  // namespace
}  // namespace stridecam
