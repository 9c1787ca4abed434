#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "app/protocol/cobs.hpp"
#include "app/protocol/crc32.hpp"

namespace stridecam::protocol {
namespace {

std::vector<std::uint8_t> encode(const std::vector<std::uint8_t>& raw) {
  std::vector<std::uint8_t> out(cobs_max_encoded_size(raw.size()));
  const auto n = cobs_encode(raw, out);
  EXPECT_TRUE(n.has_value());
  out.resize(n.value_or(0));
  return out;
}

TEST(Crc32, MatchesTheZlibCheckValue) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32(text), 0xCBF43926U);
  EXPECT_EQ(crc32({}), 0U);
}

TEST(Cobs, EncodesTheWikipediaExamples) {
  EXPECT_EQ(encode({0x00}), (std::vector<std::uint8_t>{0x01, 0x01}));
  EXPECT_EQ(encode({0x00, 0x00}), (std::vector<std::uint8_t>{0x01, 0x01, 0x01}));
  EXPECT_EQ(encode({0x11, 0x22, 0x00, 0x33}),
            (std::vector<std::uint8_t>{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(encode({0x11, 0x00, 0x00, 0x00}),
            (std::vector<std::uint8_t>{0x02, 0x11, 0x01, 0x01, 0x01}));
}

TEST(Cobs, RoundTripsRandomBlocksWithoutZeros) {
  std::mt19937 rng(7);
  for (std::size_t length : {0U, 1U, 253U, 254U, 255U, 508U, 509U, 700U}) {
    std::vector<std::uint8_t> raw(length);
    for (auto& b : raw)
      b = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng());
    const auto encoded = encode(raw);
    for (std::uint8_t b : encoded)
      ASSERT_NE(b, 0);
    EXPECT_LE(encoded.size(), cobs_max_encoded_size(length));
    std::vector<std::uint8_t> decoded(length + 8);
    const auto n = cobs_decode(encoded, decoded);
    ASSERT_TRUE(n.has_value()) << length;
    decoded.resize(*n);
    EXPECT_EQ(decoded, raw) << length;
  }
}

TEST(Cobs, RejectsMalformedBlocks) {
  std::array<std::uint8_t, 16> out{};
  const std::uint8_t runs_past_end[] = {0x05, 0x11, 0x22};
  EXPECT_FALSE(cobs_decode(runs_past_end, out).has_value());
  const std::uint8_t contains_zero[] = {0x03, 0x11, 0x00};
  EXPECT_FALSE(cobs_decode(contains_zero, out).has_value());
  const std::uint8_t too_long_for_out[] = {0x12, 1,  2,  3,  4,  5,  6,  7,  8,
                                           9,    10, 11, 12, 13, 14, 15, 16, 17};
  EXPECT_FALSE(cobs_decode(too_long_for_out, out).has_value());
}

}  // namespace
}  // namespace stridecam::protocol
