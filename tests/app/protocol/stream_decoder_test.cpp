#include "app/protocol/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>
#include <vector>

#include "app/protocol/cobs.hpp"
#include "app/protocol/crc32.hpp"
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
  decoder.feed(bytes, [&](const stridecam_link_Packet& p, std::uint32_t) {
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

// Frames numbered `sequences` in that order, each a distinct frame packet.
struct NumberedStream {
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint32_t> frame_numbers;  // the packet content of each frame sent
};

NumberedStream numbered_stream(const std::vector<std::uint32_t>& sequences) {
  stridecam_link_Packet p = make_fixture_packets()[1];
  EXPECT_EQ(p.which_body, stridecam_link_Packet_frame_tag);
  StreamBuilder stream;
  NumberedStream out;
  for (std::uint32_t sequence : sequences) {
    stream.set_sequence(sequence);
    p.body.frame.frame = sequence;  // content tells the frames apart
    stream.append(p);
    out.frame_numbers.push_back(sequence);
  }
  out.bytes = stream.bytes();
  return out;
}

struct Decoded {
  std::vector<std::uint32_t> sequences;  // as handed to on_packet
  std::vector<std::uint32_t> frames;     // the packets' frame numbers
  DecoderCounters counters;
};

Decoded decode_numbered(const std::vector<std::uint8_t>& bytes) {
  StreamDecoder decoder;
  Decoded d;
  decoder.feed(bytes, [&](const stridecam_link_Packet& p, std::uint32_t sequence) {
    d.sequences.push_back(sequence);
    d.frames.push_back(p.body.frame.frame);
    EXPECT_FALSE(p.has_sequence) << "the sequence field is framing, not content";
  });
  d.counters = decoder.counters();
  return d;
}

TEST(StreamDecoderSequence, CountsEveryGapExactlyInTheFullWidth) {
  for (std::uint32_t lost : {1U, 255U, 256U, 257U, 300U, 65'536U, 70'000U, 1'000'000U}) {
    const auto stream = numbered_stream({0, 1, 2, 3 + lost, 4 + lost});
    const Decoded d = decode_numbered(stream.bytes);
    EXPECT_EQ(d.counters.packets_missed, lost) << lost << " lost";
    EXPECT_EQ(d.counters.packets, 5U);
    EXPECT_EQ(d.counters.duplicates + d.counters.late_packets + d.counters.sequence_restarts, 0U);
    EXPECT_EQ(d.sequences, (std::vector<std::uint32_t>{0, 1, 2, 3 + lost, 4 + lost}));
  }
}

TEST(StreamDecoderSequence, CountsGapsAcrossThe32BitWrap) {
  const Decoded d = decode_numbered(numbered_stream({0xFFFFFFFEU, 0xFFFFFFFFU, 4}).bytes);
  EXPECT_EQ(d.counters.packets_missed, 4U);  // 0, 1, 2, 3
  EXPECT_EQ(d.counters.sequence_restarts, 0U);
}

TEST(StreamDecoderSequence, ADuplicateIsCountedAndNeverHandedOutAgain) {
  const Decoded d = decode_numbered(numbered_stream({0, 1, 2, 2, 3, 1, 4}).bytes);
  EXPECT_EQ(d.counters.duplicates, 2U);
  EXPECT_EQ(d.counters.packets_missed, 0U) << "a duplicate is not 255 packets missed";
  EXPECT_EQ(d.counters.packets, 5U);
  EXPECT_EQ(d.frames, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
}

TEST(StreamDecoderSequence, ALatePacketFillsItsGapAndIsHandedOut) {
  const Decoded d = decode_numbered(numbered_stream({0, 1, 3, 4, 2, 5, 2}).bytes);
  EXPECT_EQ(d.counters.late_packets, 1U);
  EXPECT_EQ(d.counters.packets_missed, 0U);
  EXPECT_EQ(d.counters.duplicates, 1U) << "the late packet's second copy";
  EXPECT_EQ(d.frames, (std::vector<std::uint32_t>{0, 1, 3, 4, 2, 5}));
}

Decoded decode_twice(const std::vector<std::uint32_t>& sequences) {
  auto twice = numbered_stream(sequences).bytes;
  const auto again = twice;
  twice.insert(twice.end(), again.begin() + 1, again.end());
  return decode_numbered(twice);
}

TEST(StreamDecoderSequence, AStreamFedTwiceIsARestartNotAGap) {
  std::vector<std::uint32_t> sequences;
  for (std::uint32_t i = 0; i < 300; ++i)
    sequences.push_back(i);
  const Decoded d = decode_twice(sequences);
  EXPECT_EQ(d.counters.sequence_restarts, 1U);
  EXPECT_EQ(d.counters.packets_missed, 0U);
  EXPECT_EQ(d.counters.packets, 600U);

  // A short one fed twice lies inside the reorder window: all duplicates.
  const Decoded s = decode_twice({0, 1, 2, 3, 4});
  EXPECT_EQ(s.counters.duplicates, 5U);
  EXPECT_EQ(s.counters.packets, 5U);
  EXPECT_EQ(s.counters.packets_missed, 0U);
}

// A wire frame of `payload` as it is, header byte `header` (no sequence field
// appended: as a device older than Packet.sequence framed its packets).
std::vector<std::uint8_t> frame_by_hand(std::uint8_t header,
                                        const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> raw{kProtocolVersion, header};
  raw.insert(raw.end(), payload.begin(), payload.end());
  const std::uint32_t crc = crc32(raw);
  for (int i = 0; i < 4; ++i)
    raw.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  std::vector<std::uint8_t> wire(kMaxEncodedFrameBytes);
  wire.resize(cobs_encode(raw, wire).value());
  wire.push_back(kFrameDelimiter);
  return wire;
}

TEST(StreamDecoderSequence, AFrameWhoseHeaderByteDisagreesWithItsSequenceFieldIsRejected) {
  stridecam_link_Packet p = make_fixture_packets()[1];
  p.has_sequence = true;
  p.sequence = 300;  // low byte 44
  std::vector<std::uint8_t> bytes{kFrameDelimiter};
  for (std::uint8_t header : std::initializer_list<std::uint8_t>{44, 45}) {
    const auto wire = frame_by_hand(header, payload_of(p));
    bytes.insert(bytes.end(), wire.begin(), wire.end());
  }
  StreamDecoder decoder;
  EXPECT_EQ(decode_all(decoder, bytes).size(), 1U);
  EXPECT_EQ(decoder.sequence(), 300U);
  EXPECT_EQ(decoder.counters().decode_errors, 1U);
}

TEST(StreamDecoderSequence, AnOlderDeviceWithoutTheFieldCountsGapsModulo256AndDuplicates) {
  const auto payload = payload_of(make_fixture_packets()[1]);
  std::vector<std::uint8_t> bytes{kFrameDelimiter};
  for (std::uint8_t header : std::initializer_list<std::uint8_t>{250, 251, 251, 3}) {
    const auto wire = frame_by_hand(header, payload);
    bytes.insert(bytes.end(), wire.begin(), wire.end());
  }
  StreamDecoder decoder;
  EXPECT_EQ(decode_all(decoder, bytes).size(), 3U);
  EXPECT_EQ(decoder.counters().duplicates, 1U);
  EXPECT_EQ(decoder.counters().packets_missed, 7U);  // 252 ... 255, 0, 1, 2
}

TEST(StreamDecoder, APartialFrameAtTheEndOfTheInputIsCountedByFinish) {
  StreamBuilder stream;
  stream.append(make_fixture_packets()[1]);
  auto bytes = stream.bytes();
  const auto second = StreamBuilder().append(make_fixture_packets()[2]);
  bytes.insert(bytes.end(), second.begin(), second.begin() + 7);  // cut off, no delimiter
  StreamDecoder decoder;
  EXPECT_EQ(decode_all(decoder, bytes).size(), 1U);
  EXPECT_EQ(decoder.finish(), DecodeEvent::kTruncatedFrame);
  EXPECT_EQ(decoder.counters().truncated_frames, 1U);
  EXPECT_EQ(decoder.counters().bytes_skipped, 7U);
  EXPECT_EQ(decoder.finish(), DecodeEvent::kNone) << "counted once";
}

// A SessionStart payload encoded by hand (protocol_version 1, device_id),
// so any bytes can be put in the string.
std::vector<std::uint8_t> session_start_payload(const std::string& device_id) {
  std::vector<std::uint8_t> inner{0x08, 0x01, 0x12, static_cast<std::uint8_t>(device_id.size())};
  inner.insert(inner.end(), device_id.begin(), device_id.end());
  std::vector<std::uint8_t> payload{0x0a, static_cast<std::uint8_t>(inner.size())};
  payload.insert(payload.end(), inner.begin(), inner.end());
  return payload;
}

TEST(StreamDecoder, AStringThatIsNotUtf8IsABadPacket) {
  for (const std::string id : {"\xff\xfe", "ab\xc3", "\xc0\xaf", "\xed\xa0\x80"}) {
    StreamBuilder stream;
    stream.append_payload(session_start_payload(id));
    StreamDecoder decoder;
    EXPECT_TRUE(decode_all(decoder, stream.bytes()).empty()) << "accepted a non-UTF-8 device_id";
    EXPECT_EQ(decoder.counters().decode_errors, 1U);
  }
  StreamBuilder stream;
  stream.append_payload(
      session_start_payload("r\xc3\xa4"
                            "d-\xe2\x82\xac-\xf0\x9f\x8f\x83"));
  StreamDecoder decoder;
  EXPECT_EQ(decode_all(decoder, stream.bytes()).size(), 1U) << "UTF-8 of 2, 3 and 4 bytes";
}

TEST(StreamDecoder, ADeviceIdOf24BytesIsAcceptedAndOf25Rejected) {
  const std::string id24 = "abcdefghijklmnopqrstuvwx";
  StreamBuilder stream;
  stream.append_payload(session_start_payload(id24));
  stream.append_payload(session_start_payload(id24 + "y"));
  StreamDecoder decoder;
  std::vector<std::string> ids;
  decoder.feed(stream.bytes(), [&](const stridecam_link_Packet& p, std::uint32_t) {
    ids.emplace_back(p.body.session_start.device_id);
  });
  EXPECT_EQ(ids, std::vector<std::string>{id24});
  EXPECT_EQ(decoder.counters().decode_errors, 1U);
}

TEST(WireString, CutsALongTextAtACharacterBoundaryAndRefusesNonUtf8) {
  stridecam_link_SessionStart s = stridecam_link_SessionStart_init_zero;
  EXPECT_TRUE(set_wire_string(s.device_id, "abcdefghijklmnopqrstuvwx"));
  EXPECT_STREQ(s.device_id, "abcdefghijklmnopqrstuvwx");
  // 23 ASCII bytes and a 2-byte character: the character does not fit whole.
  EXPECT_FALSE(set_wire_string(s.device_id, "abcdefghijklmnopqrstuvw\xc3\xa4"));
  EXPECT_STREQ(s.device_id, "abcdefghijklmnopqrstuvw");
  EXPECT_FALSE(set_wire_string(s.device_id, "\xff\xfe"));
  EXPECT_STREQ(s.device_id, "");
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
  decoder.feed(dirty, [&](const stridecam_link_Packet& p, std::uint32_t) {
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
