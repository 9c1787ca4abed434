#include "app/protocol/link_budget.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "app/protocol/link_frame.hpp"
#include "tests/app/protocol/protocol_fixture.hpp"
#include "tests/app/protocol/stream_builder.hpp"

namespace stridecam::protocol {
namespace {

constexpr std::uint32_t kBauds[] = {9600,   19200,  38400,  57600,  115200,
                                    230400, 460800, 500000, 576000, 921600};

TEST(LinkBudget, EveryBaudRateGetsAPlanThatFitsItsBudget) {
  for (std::uint32_t baud : kBauds) {
    const LinkPlan plan = plan_link({.baud = baud, .fps = 120.0});
    EXPECT_TRUE(plan.fits) << baud;
    EXPECT_EQ(plan.capacity_bytes_per_s, baud / 10);
    EXPECT_LE(plan.frame_bytes_per_s + plan.control_reserve_bytes_per_s, plan.budget_bytes_per_s)
        << baud;
    std::printf("baud %6u: mode %d decimation %u batch %u, worst %u B/s of %u (%.0f%%)\n", baud,
                plan.mode, plan.decimation, plan.frames_per_batch,
                plan.frame_bytes_per_s + plan.control_reserve_bytes_per_s,
                plan.capacity_bytes_per_s,
                100.0 * (plan.frame_bytes_per_s + plan.control_reserve_bytes_per_s) /
                    plan.capacity_bytes_per_s);
  }
}

// Issue 7's 60 % is the measured stream's (link_pty_test). The planned worst
// case was 6881 B/s (59.7 %) before the frame's fit (2 bytes a valid frame,
// 240 B/s at 120 fps) and is 7121 B/s (61.8 %) with it.
TEST(LinkBudget, At115200Baud120FpsGoesFullRateWithin62PercentWorstCase) {
  const LinkPlan plan = plan_link({.baud = 115200, .fps = 120.0});
  EXPECT_EQ(plan.mode, stridecam_link_FrameMode_FRAME_MODE_FULL_RATE);
  EXPECT_EQ(plan.decimation, 1U);
  EXPECT_LE(plan.frame_bytes_per_s + plan.control_reserve_bytes_per_s, 0.62 * 11520);
}

TEST(LinkBudget, At9600BaudTheStreamDecimatesAndBatches) {
  const LinkPlan plan = plan_link({.baud = 9600, .fps = 120.0});
  EXPECT_EQ(plan.mode, stridecam_link_FrameMode_FRAME_MODE_DECIMATED);
  EXPECT_GT(plan.decimation, 1U);
  EXPECT_EQ(plan.frames_per_batch, 8U);
  // The coarsest plan that fits is chosen: one step less decimation would not.
  const double finer = 120.0 / (plan.decimation - 1) / 8 *
                       worst_frame_batch_wire_bytes(8, plan.decimation - 1, 120.0);
  EXPECT_GT(finer + plan.control_reserve_bytes_per_s, plan.budget_bytes_per_s);
}

TEST(LinkBudget, At57600BaudTheStreamBatchesEveryFrame) {
  const LinkPlan plan = plan_link({.baud = 57600, .fps = 120.0});
  EXPECT_EQ(plan.mode, stridecam_link_FrameMode_FRAME_MODE_BATCHED);
  EXPECT_EQ(plan.decimation, 1U);
  EXPECT_GE(plan.frames_per_batch, 2U);
}

TEST(LinkBudget, WorstCaseSizesBoundTheFixturePackets) {
  std::printf(
      "wire bytes (framing included), worst case: frame %u, batch of 8 %u, gait event %u, "
      "stride %u, status %u; largest frame any packet can make %zu\n",
      worst_frame_angles_wire_bytes(), worst_frame_batch_wire_bytes(8, 1, 120.0),
      worst_gait_event_wire_bytes(), worst_stride_wire_bytes(), worst_status_wire_bytes(),
      kMaxWireFrameBytes);
  for (const auto& p : testing::make_fixture_packets()) {
    testing::StreamBuilder b;
    const std::size_t wire = b.append(p).size();
    std::printf("  fixture %-13d payload %3zu B, wire %3zu B\n", p.which_body,
                testing::payload_of(p).size(), wire);
    EXPECT_LE(wire, kMaxWireFrameBytes);
    if (p.which_body == stridecam_link_Packet_frame_tag) {
      EXPECT_LE(wire, worst_frame_angles_wire_bytes());
    }
    if (p.which_body == stridecam_link_Packet_gait_event_tag) {
      EXPECT_LE(wire, worst_gait_event_wire_bytes());
    }
    if (p.which_body == stridecam_link_Packet_stride_tag) {
      EXPECT_LE(wire, worst_stride_wire_bytes());
    }
    if (p.which_body == stridecam_link_Packet_status_tag) {
      EXPECT_LE(wire, worst_status_wire_bytes());
    }
  }
}

}  // namespace
}  // namespace stridecam::protocol
