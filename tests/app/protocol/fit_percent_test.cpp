// The frame's fit quality on the wire: percent, one varint byte, present in
// valid frames only; a packet from a device older than the field (no fit)
// still decodes, and a fit out of range does not.
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "app/protocol/frame_packer.hpp"
#include "app/protocol/packet_codec.hpp"
#include "app/protocol/packet_text.hpp"

namespace stridecam::protocol {
namespace {

FrameSample sample(std::uint32_t frame, bool valid, float fit) {
  FrameSample s;
  s.frame = frame;
  s.sensor_time_us = frame * 8333ULL;
  s.valid = valid;
  s.fit = fit;
  for (std::size_t i = 0; i < kSegmentCount; ++i)
    s.segment_deg[i] = 10.0F * static_cast<float>(i) - 35.0F;
  return s;
}

// Each packet the packer emits, through the wire bytes and back.
std::vector<stridecam_link_Packet> round_trip(stridecam_link_FrameMode mode,
                                              std::uint32_t per_batch,
                                              const std::vector<FrameSample>& samples) {
  LinkPlan plan;
  plan.mode = mode;
  plan.frames_per_batch = per_batch;
  FramePacker packer;
  packer.configure(plan);
  std::vector<stridecam_link_Packet> decoded;
  auto emit = [&](const stridecam_link_Packet& p, std::uint32_t) {
    std::array<std::uint8_t, 512> bytes{};
    const auto n = encode_packet(p, bytes);
    EXPECT_TRUE(n.has_value());
    stridecam_link_Packet back;
    EXPECT_TRUE(decode_packet(std::span(bytes.data(), n.value_or(0)), back));
    decoded.push_back(back);
  };
  for (const FrameSample& s : samples)
    packer.add(s, emit);
  packer.flush(emit);
  return decoded;
}

TEST(FitPercent, RoundsAndClampsIntoZeroToOneHundred) {
  EXPECT_EQ(to_fit_percent(0.874F), 87);
  EXPECT_EQ(to_fit_percent(0.875F), 88);
  EXPECT_EQ(to_fit_percent(1.0F), 100);
  EXPECT_EQ(to_fit_percent(1.7F), 100);
  EXPECT_EQ(to_fit_percent(-0.2F), 0);
  EXPECT_EQ(to_fit_percent(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(FitPercent, AFramePacketRoundTripsItsFitOnlyWhenValid) {
  const auto packets = round_trip(stridecam_link_FrameMode_FRAME_MODE_FULL_RATE, 1,
                                  {sample(7, true, 0.634F), sample(8, false, 0.9F)});
  ASSERT_EQ(packets.size(), 2U);
  const stridecam_link_FrameAngles& valid = packets[0].body.frame;
  EXPECT_TRUE(valid.has_fit_percent);
  EXPECT_EQ(valid.fit_percent, 63U);
  EXPECT_FALSE(packets[1].body.frame.has_fit_percent) << "no fit in an invalid frame";
}

TEST(FitPercent, ABatchCarriesOneFitPerValidEntryInOrder) {
  const auto packets = round_trip(stridecam_link_FrameMode_FRAME_MODE_BATCHED, 4,
                                  {sample(0, true, 0.91F), sample(1, false, 0.5F),
                                   sample(2, true, 0.42F), sample(3, true, 1.0F)});
  ASSERT_EQ(packets.size(), 1U);
  const stridecam_link_FrameBatch& b = packets[0].body.frame_batch;
  ASSERT_EQ(b.fit_percent_count, 3U);
  EXPECT_EQ(b.fit_percent[0], 91U);
  EXPECT_EQ(b.fit_percent[1], 42U);
  EXPECT_EQ(b.fit_percent[2], 100U);
}

TEST(FitPercent, CostsTwoBytesAValidFrame) {
  stridecam_link_Packet p = stridecam_link_Packet_init_zero;
  p.which_body = stridecam_link_Packet_frame_tag;
  p.body.frame.frame = 1000;
  p.body.frame.valid = true;
  p.body.frame.segment_cdeg_count = kSegmentCount;
  const std::size_t without = encoded_packet_size(p);
  p.body.frame.has_fit_percent = true;
  p.body.frame.fit_percent = kMaxFitPercent;
  EXPECT_EQ(encoded_packet_size(p), without + 2);
}

// A valid frame packet, and a batch of two valid entries, as a device that
// sends no fit writes them.
stridecam_link_Packet valid_frame_without_fit() {
  stridecam_link_Packet frame = stridecam_link_Packet_init_zero;
  frame.which_body = stridecam_link_Packet_frame_tag;
  frame.body.frame.valid = true;
  frame.body.frame.segment_cdeg_count = kSegmentCount;
  return frame;
}

stridecam_link_Packet two_valid_entries_without_fit() {
  stridecam_link_Packet batch = stridecam_link_Packet_init_zero;
  batch.which_body = stridecam_link_Packet_frame_batch_tag;
  batch.body.frame_batch.frame_step = 1;
  batch.body.frame_batch.entry_count = 2;
  batch.body.frame_batch.sensor_time_delta_us_count = 1;
  batch.body.frame_batch.valid_mask = 0b11;
  batch.body.frame_batch.segment_cdeg_count = 2 * kSegmentCount;
  return batch;
}

TEST(FitPercent, AnOlderDevicesPacketsWithoutFitStillDecode) {
  stridecam_link_Packet frame = valid_frame_without_fit();
  EXPECT_TRUE(is_well_formed(frame));
  stridecam_link_Packet batch = two_valid_entries_without_fit();
  EXPECT_TRUE(is_well_formed(batch));
  CsvPacketWriter csv;
  TextSink out;
  csv.append(frame, out);
  const std::string text(out.view());
  EXPECT_EQ(text.substr(text.size() - 2), ",\n") << "an empty fit: " << text;
}

TEST(FitPercent, AFitOutOfRangeOrOnAnInvalidFrameOrMiscountedIsRejected) {
  stridecam_link_Packet frame = valid_frame_without_fit();
  frame.body.frame.has_fit_percent = true;
  frame.body.frame.fit_percent = 101;
  EXPECT_FALSE(is_well_formed(frame));
  frame.body.frame.fit_percent = 100;
  EXPECT_TRUE(is_well_formed(frame));
  frame.body.frame.valid = false;
  frame.body.frame.segment_cdeg_count = 0;
  EXPECT_FALSE(is_well_formed(frame)) << "a fit without angles";
  stridecam_link_Packet batch = two_valid_entries_without_fit();
  batch.body.frame_batch.fit_percent_count = 1;  // two valid entries
  EXPECT_FALSE(is_well_formed(batch));
}

TEST(FitPercent, DecodeShowsTheFitInJsonAndCsv) {
  const auto packets =
      round_trip(stridecam_link_FrameMode_FRAME_MODE_FULL_RATE, 1, {sample(3, true, 0.58F)});
  ASSERT_EQ(packets.size(), 1U);
  TextSink json;
  append_packet_json(packets[0], json);
  EXPECT_NE(json.view().find("\"fit_percent\":58}"), std::string_view::npos) << json.view();
  CsvPacketWriter csv;
  TextSink rows;
  csv.append(packets[0], rows);
  const std::string text(rows.view());
  EXPECT_NE(text.find(",l_foot,fit\n"), std::string::npos) << text;
  EXPECT_EQ(text.substr(text.size() - 6), ",0.58\n") << text;
}

}  // namespace
}  // namespace stridecam::protocol
