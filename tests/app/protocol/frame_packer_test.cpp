#include "app/protocol/frame_packer.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stridecam::protocol {
namespace {

struct Emitted {
  stridecam_link_Packet packet;
  std::uint32_t frames;
};

FrameSample sample(std::uint32_t frame, bool valid = true) {
  FrameSample s;
  s.frame = frame;
  s.sensor_time_us = frame * 8333ULL + (frame % 3);
  s.valid = valid;
  for (std::size_t i = 0; i < kSegmentCount; ++i)
    s.segment_deg[i] = static_cast<float>(frame) + 0.25F * static_cast<float>(i);
  return s;
}

LinkPlan plan(stridecam_link_FrameMode mode, std::uint32_t decimation, std::uint32_t batch) {
  LinkPlan p;
  p.mode = mode;
  p.decimation = decimation;
  p.frames_per_batch = batch;
  return p;
}

TEST(ToCentidegrees, RoundsAndWrapsIntoTheContractRange) {
  EXPECT_EQ(to_centidegrees(12.34F), 1234);
  EXPECT_EQ(to_centidegrees(-0.004F), 0);
  EXPECT_EQ(to_centidegrees(-12.345678F), -1235);
  EXPECT_EQ(to_centidegrees(180.0F), 18000);
  EXPECT_EQ(to_centidegrees(-180.0F), 18000);
  EXPECT_EQ(to_centidegrees(190.0F), -17000);
  EXPECT_EQ(to_centidegrees(-541.0F), 17900);
}

TEST(FramePacker, FullRateSendsOneFramePacketPerFrame) {
  FramePacker packer;
  packer.configure(plan(stridecam_link_FrameMode_FRAME_MODE_FULL_RATE, 1, 1));
  std::vector<Emitted> out;
  auto emit = [&](const stridecam_link_Packet& p, std::uint32_t n) { out.push_back({p, n}); };
  EXPECT_TRUE(packer.add(sample(10), emit));
  EXPECT_TRUE(packer.add(sample(11, false), emit));
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[0].packet.which_body, stridecam_link_Packet_frame_tag);
  EXPECT_EQ(out[0].packet.body.frame.frame, 10U);
  EXPECT_EQ(out[0].packet.body.frame.sensor_time_us, 10 * 8333ULL + 1);
  ASSERT_EQ(out[0].packet.body.frame.segment_cdeg_count, 8U);
  EXPECT_EQ(out[0].packet.body.frame.segment_cdeg[3], 1075);
  EXPECT_FALSE(out[1].packet.body.frame.valid);
  EXPECT_EQ(out[1].packet.body.frame.segment_cdeg_count, 0U);
  EXPECT_EQ(packer.pending_frames(), 0U);
}

TEST(FramePacker, BatchesCarryDeltasAndTheValidMask) {
  FramePacker packer;
  packer.configure(plan(stridecam_link_FrameMode_FRAME_MODE_BATCHED, 1, 4));
  std::vector<Emitted> out;
  auto emit = [&](const stridecam_link_Packet& p, std::uint32_t n) { out.push_back({p, n}); };
  for (std::uint32_t f = 0; f < 10; ++f)
    packer.add(sample(f, f != 2), emit);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(packer.pending_frames(), 2U);
  const stridecam_link_FrameBatch& b = out[0].packet.body.frame_batch;
  EXPECT_EQ(out[0].frames, 4U);
  EXPECT_EQ(b.first_frame, 0U);
  EXPECT_EQ(b.frame_step, 1U);
  EXPECT_EQ(b.entry_count, 4U);
  EXPECT_EQ(b.valid_mask, 0b1011U);
  ASSERT_EQ(b.segment_cdeg_count, 24U);
  EXPECT_EQ(b.segment_cdeg[16], 300);  // entry 3 (entry 2 invalid), segment 0
  ASSERT_EQ(b.sensor_time_delta_us_count, 3U);
  EXPECT_EQ(b.sensor_time_delta_us[0], 8334U);
  EXPECT_EQ(b.sensor_time_delta_us[1], 8334U);
  EXPECT_EQ(b.sensor_time_delta_us[2], 8331U);
  EXPECT_EQ(out[1].packet.body.frame_batch.first_frame, 4U);
  packer.flush(emit);
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(out[2].frames, 2U);
  EXPECT_EQ(out[2].packet.body.frame_batch.entry_count, 2U);
  EXPECT_EQ(packer.pending_frames(), 0U);
}

TEST(FramePacker, DecimationKeepsEveryNthFrame) {
  FramePacker packer;
  packer.configure(plan(stridecam_link_FrameMode_FRAME_MODE_DECIMATED, 3, 8));
  std::vector<Emitted> out;
  auto emit = [&](const stridecam_link_Packet& p, std::uint32_t n) { out.push_back({p, n}); };
  int decimated = 0;
  for (std::uint32_t f = 100; f < 124; ++f)
    decimated += packer.add(sample(f), emit) ? 0 : 1;
  EXPECT_EQ(decimated, 16);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].packet.body.frame_batch.first_frame, 100U);
  EXPECT_EQ(out[0].packet.body.frame_batch.frame_step, 3U);
  EXPECT_EQ(out[0].packet.body.frame_batch.entry_count, 8U);
  EXPECT_EQ(out[0].packet.body.frame_batch.segment_cdeg[56], 12100);  // entry 7 = frame 121
}

TEST(FramePacker, AFrameNumberGapClosesTheOpenBatch) {
  FramePacker packer;
  packer.configure(plan(stridecam_link_FrameMode_FRAME_MODE_BATCHED, 1, 4));
  std::vector<Emitted> out;
  auto emit = [&](const stridecam_link_Packet& p, std::uint32_t n) { out.push_back({p, n}); };
  for (std::uint32_t f : {0U, 1U, 2U, 5U})
    packer.add(sample(f), emit);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].frames, 3U);
  EXPECT_EQ(out[0].packet.body.frame_batch.entry_count, 3U);
  EXPECT_EQ(packer.pending_frames(), 1U);
}

}  // namespace
}  // namespace stridecam::protocol
