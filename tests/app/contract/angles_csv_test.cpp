// angles.csv rows from both writers: the same columns, each writer's own
// rounding (printf for analyze, LineBuilder on the device).
#include "app/contract/angles_csv.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>

#include "tests/support/allocation_guard.hpp"

namespace stridecam::contract {
namespace {

SegmentAngles sample_angles() {
  SegmentAngles s;
  s.trunk_deg = 5.5f;
  s.pelvis_deg = -2.25f;
  s.thigh_deg[kRight] = 20.0f;
  s.thigh_deg[kLeft] = -10.5f;
  s.shank_deg[kRight] = 5.0f;
  s.shank_deg[kLeft] = -30.0f;
  s.foot_deg[kRight] = 95.0f;
  s.foot_deg[kLeft] = 60.0f;
  return s;
}

std::string analysis_row(std::int64_t frame, double fps, const SegmentAngles* angles,
                         float fit = 0.875F) {
  char row[kAnglesRowCapacity];
  return {row, format_angles_row(row, sizeof row, frame, fps, angles, fit)};
}

std::string live_row(std::uint64_t frame, double time_s, const SegmentAngles* angles,
                     float fit = 0.875F) {
  std::array<char, 512> buffer{};
  return std::string(format_live_angles_row(buffer, frame, time_s, angles, fit));
}

std::size_t fields(std::string_view line) {
  std::size_t commas = 0;
  for (char c : line)
    commas += c == ',';
  return commas + 1;
}

TEST(AnglesCsv, TheHeaderNamesFrameTimeValidEveryAngleColumnAndFit) {
  EXPECT_EQ(kAnglesCsvHeader,
            "frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,"
            "r_hip,l_hip,r_knee,l_knee,r_ankle,l_ankle,fit\n");
  EXPECT_EQ(fields(kAnglesCsvHeader), 3 + kAngleColumns + 1);
  // A file of angles alone is the same up to l_ankle.
  EXPECT_EQ(kAnglesCsvHeader.substr(0, kAnglesOnlyCsvHeader.size() - 1),
            kAnglesOnlyCsvHeader.substr(0, kAnglesOnlyCsvHeader.size() - 1));
  EXPECT_EQ(fields(kAnglesOnlyCsvHeader), 3 + kAngleColumns);
}

TEST(AnglesCsv, FitFollowsTheAnglesWithThreeDecimalsAndIsEmptyInInvalidRows) {
  const SegmentAngles s = sample_angles();
  for (const std::string& row :
       {analysis_row(3, 120.0, &s, 0.8126F), live_row(3, 0.025, &s, 0.8126F)}) {
    EXPECT_EQ(fields(row), fields(kAnglesCsvHeader)) << row;
    EXPECT_EQ(row.substr(row.rfind(',')), ",0.813\n") << row;
  }
  for (const std::string& row :
       {analysis_row(4, 120.0, nullptr, 0.8F), live_row(4, 0.03, nullptr, 0.8F)}) {
    EXPECT_EQ(fields(row), fields(kAnglesCsvHeader)) << row;
    EXPECT_EQ(row.substr(row.size() - 3), ",,\n") << "no fit for an invalid frame: " << row;
  }
}

TEST(AnglesCsv, ColumnsFollowTheHeaderWithJointsDerivedFromSegments) {
  const auto c = angle_columns(sample_angles());
  const std::array<float, kAngleColumns> expected = {5.5f,   -2.25f, 20.0f, -10.5f, 5.0f,
                                                     -30.0f, 95.0f,  60.0f, 25.5f,  -5.0f,
                                                     15.0f,  19.5f,  0.0f,  0.0f};
  EXPECT_EQ(c, expected);
}

TEST(AnglesCsv, AnalyzeWritesTrackedAndUntrackedFrames) {
  const SegmentAngles s = sample_angles();
  EXPECT_EQ(analysis_row(3, 120.0, &s),
            "3,0.025000,1,5.50,-2.25,20.00,-10.50,5.00,-30.00,95.00,60.00,25.50,-5.00,15.00,"
            "19.50,0.00,0.00,0.875\n");
  EXPECT_EQ(analysis_row(4, 120.0, nullptr), "4,0.033333,0,,,,,,,,,,,,,,,\n");
}

TEST(AnglesCsv, TheDeviceWritesTheSameColumnsWithoutAllocating) {
  const SegmentAngles s = sample_angles();
  std::array<char, 512> buffer{};
  std::string_view tracked, untracked;
  {
    stridecam::testing::AllocationGuard guard;
    tracked = format_live_angles_row(buffer, 3, 0.025, &s, 0.875F);
    EXPECT_EQ(guard.allocations(), 0U);
  }
  EXPECT_EQ(tracked,
            "3,0.025000,1,5.50,-2.25,20.00,-10.50,5.00,-30.00,95.00,60.00,25.50,-5.00,15.00,"
            "19.50,0.00,0.00,0.875\n");
  untracked = format_live_angles_row(buffer, 4, 1.0 / 30, nullptr, 0.875F);
  EXPECT_EQ(untracked, "4,0.033333,0,,,,,,,,,,,,,,,\n");
}

TEST(AnglesCsv, TheWritersRoundHalvesAndTinyNegativesEachTheirOwnWay) {
  SegmentAngles s;
  s.trunk_deg = 0.125f;    // exactly half way at two decimals
  s.pelvis_deg = -0.001f;  // rounds to zero
  EXPECT_EQ(analysis_row(0, 100.0, &s).substr(0, 25), "0,0.000000,1,0.12,-0.00,0");
  EXPECT_EQ(live_row(0, 0.0, &s).substr(0, 24), "0,0.000000,1,0.13,0.00,0");
}

TEST(AnglesCsv, TheDeviceRowIsEmptyWhenItDoesNotFit) {
  const SegmentAngles s = sample_angles();
  std::array<char, 40> small{};
  EXPECT_TRUE(format_live_angles_row(small, 3, 0.025, &s, 1.0F).empty());
}

}  // namespace
}  // namespace stridecam::contract
