#include "app/protocol/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "tests/app/protocol/protocol_fixture.hpp"
#include "tests/app/protocol/stream_builder.hpp"

namespace stridecam::protocol {
namespace {

using testing::make_fixture_packets;
using testing::payload_of;
using testing::StreamBuilder;

std::vector<std::vector<std::uint8_t>> decode_all(StreamDecoder& decoder,
                                                  const std::vector<std::uint8_t>& bytes) {
  std::vector<std::vector<std::uint8_t>> payloads;
  decoder.feed(bytes, [&](const stridecam_link_Packet& p, std::uint8_t) {
    payloads.push_back(payload_of(p));
  });
  return payloads;
}

TEST(StreamDecoder, DecodesEveryMessageTypeIntoTheBytesThatWentIn) {
  StreamBuilder stream;
  std::vector<std::vector<std::uint8_t>> sent;
  for (const auto& p : make_fixture_packets()) {
    stream.append(p);
    sent.push_back(payload_of(p));
  }
  StreamDecoder decoder;
  EXPECT_EQ(decode_all(decoder, stream.bytes()), sent);
  EXPECT_EQ(decoder.counters().packets, sent.size());
  EXPECT_EQ(decoder.counters().resyncs, 0U);
  EXPECT_EQ(decoder.counters().packets_missed, 0U);
}

TEST(StreamDecoder, AReaderJoiningMidStreamDecodesTheNextCompleteFrame) {
  const auto packets = make_fixture_packets();
  StreamBuilder stream;
  std::vector<std::size_t> frame_ends;
  for (int round = 0; round < 3; ++round) {
    for (const auto& p : packets) {
      stream.append(p);
      frame_ends.push_back(stream.bytes().size());
    }
  }
  const auto& bytes = stream.bytes();
  for (std::size_t join = 1; join < bytes.size(); join += 7) {
    StreamDecoder decoder;
    const std::vector<std::uint8_t> tail(bytes.begin() + static_cast<std::ptrdiff_t>(join),
                                         bytes.end());
    const auto decoded = decode_all(decoder, tail);
    // Frames that start at or after the join point all arrive.
    std::size_t complete = 0;
    for (std::size_t i = 0; i < frame_ends.size(); ++i) {
      const std::size_t start = i == 0 ? 1 : frame_ends[i - 1];
      if (start >= join) ++complete;
    }
    ASSERT_EQ(decoded.size(), complete) << "join at byte " << join;
    EXPECT_EQ(decoder.counters().crc_errors + decoder.counters().malformed_frames, 0U)
        << "a partial first frame is a join, not corruption";
  }
}

TEST(StreamDecoder, CountsACorruptFrameAndResyncsOnTheNext) {
  const auto packets = make_fixture_packets();
  StreamBuilder stream;
  stream.append(packets[1]);
  auto corrupted = stream.bytes();
  corrupted[5] ^= 0x40;
  StreamBuilder tail;
  tail.append(packets[4]);
  corrupted.insert(corrupted.end(), tail.bytes().begin() + 1, tail.bytes().end());
  StreamDecoder decoder;
  const auto decoded = decode_all(decoder, corrupted);
  ASSERT_EQ(decoded.size(), 1U);
  EXPECT_EQ(decoded[0], payload_of(packets[4]));
  EXPECT_EQ(decoder.counters().crc_errors + decoder.counters().malformed_frames, 1U);
  EXPECT_EQ(decoder.counters().resyncs, 1U);
}

TEST(StreamDecoder, SkipsAnOversizeRunOfNonZeroBytes) {
  std::vector<std::uint8_t> bytes{0};
  bytes.insert(bytes.end(), 5 * kMaxEncodedFrameBytes, 0x55);
  StreamBuilder stream;
  stream.append(make_fixture_packets()[0]);
  bytes.insert(bytes.end(), stream.bytes().begin(), stream.bytes().end());
  StreamDecoder decoder;
  EXPECT_EQ(decode_all(decoder, bytes).size(), 1U);
  EXPECT_EQ(decoder.counters().oversize_frames, 1U);
}

// 10^6 bytes of corruption (overwritten runs, inserted bursts, bit flips,
// deleted runs) in a ~4 MB stream: no crash, and every packet the decoder
// accepts is byte-for-byte one that was sent.
TEST(StreamDecoder, RandomCorruptionYieldsNoMessageThatWasNotSent) {
  const auto fixture = make_fixture_packets();
  std::set<std::vector<std::uint8_t>> sent;
  StreamBuilder stream;
  std::size_t packets_sent = 0;
  std::mt19937 rng(2026);
  for (std::uint32_t i = 0; stream.bytes().size() < 4'000'000; ++i) {
    stridecam_link_Packet p = fixture[i % fixture.size()];
    if (p.which_body == stridecam_link_Packet_frame_tag) {
      p.body.frame.frame = i;  // distinct packets, so a mix-up of two cannot hide
      for (pb_size_t k = 0; k < p.body.frame.segment_cdeg_count; ++k) {
        p.body.frame.segment_cdeg[k] = static_cast<std::int32_t>(rng() % 35999) - 17998;
      }
    }
    stream.append(p);
    sent.insert(payload_of(p));
    ++packets_sent;
  }
  const auto& clean = stream.bytes();
  std::vector<std::uint8_t> dirty;
  dirty.reserve(clean.size() + 1'000'000);
  std::size_t corrupted = 0;
  std::size_t read = 0;
  while (read < clean.size()) {
    const std::size_t keep = std::min<std::size_t>(rng() % 300, clean.size() - read);
    dirty.insert(dirty.end(), clean.begin() + static_cast<std::ptrdiff_t>(read),
                 clean.begin() + static_cast<std::ptrdiff_t>(read + keep));
    read += keep;
    if (corrupted >= 1'000'000 || read >= clean.size()) continue;
    const std::size_t run = 1 + rng() % 128;
    switch (rng() % 4) {
      case 0:  // overwrite
        for (std::size_t k = 0; k < run && read < clean.size(); ++k, ++read, ++corrupted) {
          dirty.push_back(static_cast<std::uint8_t>(rng()));
        }
        break;
      case 1:  // insert a burst
        for (std::size_t k = 0; k < run; ++k, ++corrupted)
          dirty.push_back(static_cast<std::uint8_t>(rng()));
        break;
      case 2:  // flip one bit
        dirty.push_back(static_cast<std::uint8_t>(clean[read++] ^ (1U << (rng() % 8))));
        ++corrupted;
        break;
      default:  // delete a run
        read = std::min(clean.size(), read + run);
        corrupted += run;
        break;
    }
  }
  ASSERT_GE(corrupted, 1'000'000U);

  StreamDecoder decoder;
  std::size_t accepted = 0;
  decoder.feed(dirty, [&](const stridecam_link_Packet& p, std::uint8_t) {
    ++accepted;
    ASSERT_EQ(sent.count(payload_of(p)), 1U) << "decoded a packet that was never sent";
  });
  const DecoderCounters& c = decoder.counters();
  EXPECT_EQ(c.packets, accepted);
  EXPECT_GT(accepted, packets_sent / 5) << "untouched frames still decode";
  EXPECT_GT(c.resyncs, 1000U);
  EXPECT_GT(c.packets_missed, 0U);
  std::printf(
      "corrupted %zu bytes in %zu; accepted %zu of %zu frames; crc %llu, malformed %llu, "
      "oversize %llu, decode errors %llu\n",
      corrupted, dirty.size(), accepted, packets_sent,
      static_cast<unsigned long long>(c.crc_errors),
      static_cast<unsigned long long>(c.malformed_frames),
      static_cast<unsigned long long>(c.oversize_frames),
      static_cast<unsigned long long>(c.decode_errors));
}

}  // namespace
}  // namespace stridecam::protocol
