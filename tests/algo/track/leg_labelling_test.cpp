#include "algo/track/leg_labelling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace stridecam {
namespace {

constexpr float kPi = 3.14159265F;
constexpr int kFramesPerStride = 120;  // 1 s at 120 fps: the thighs cross twice

// Running thighs: 30 degrees each way of the vertical, in antiphase, so they
// cross at frames 0, 60, 120, ... Every frame tracked and posed; `vote` is
// what each frame's evidence says (> 0: chain 0 is near).
std::vector<LegLabelFrame> running(int frames, float vote) {
  std::vector<LegLabelFrame> out(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) {
    const float a = 0.52F * std::sin(2.0F * kPi * static_cast<float>(i) / kFramesPerStride);
    LegLabelFrame& f = out[static_cast<std::size_t>(i)];
    f.tracked = true;
    f.posed = true;
    f.thigh_rad[0] = a;
    f.thigh_rad[1] = -a;
    f.vote = vote;
  }
  return out;
}

void set_votes(std::vector<LegLabelFrame>& frames, int from, int to, float vote) {
  for (int i = from; i < to; ++i)
    frames[static_cast<std::size_t>(i)].vote = vote;
}

std::vector<std::uint8_t> labels(const std::vector<LegLabelFrame>& frames,
                                 const LegLabellingConfig& config = {}) {
  std::vector<std::uint8_t> near(frames.size(), 7);
  EXPECT_TRUE(label_near_chains(frames, config, near).is_ok());
  return near;
}

int count_of(const std::vector<std::uint8_t>& near, int from, int to, std::uint8_t chain) {
  int n = 0;
  for (int i = from; i < to; ++i)
    n += near[static_cast<std::size_t>(i)] == chain ? 1 : 0;
  return n;
}

TEST(LegLabelling, ExchangesTheLabelsAtTheCrossingWhereTheChainsExchanged) {
  // The optimiser exchanged the chains at the crossing at frame 240: the
  // evidence says chain 0 is near before it and chain 1 after it.
  std::vector<LegLabelFrame> frames = running(600, 0.5F);
  set_votes(frames, 240, 600, -0.5F);
  const std::vector<std::uint8_t> near = labels(frames);
  // The crossing's frames (thighs within 12 degrees: 237-243) keep the
  // label before it; the exchange shows where the legs have parted.
  EXPECT_EQ(count_of(near, 0, 244, 0), 244);
  EXPECT_EQ(count_of(near, 244, 600, 1), 356);
}

TEST(LegLabelling, HoldsTheLabelsThroughAStretchOfWeakContraryEvidence) {
  // One half stride's votes read the wrong way, weakly: an exchange there
  // and back would cost more than that evidence is worth.
  std::vector<LegLabelFrame> frames = running(600, 0.5F);
  set_votes(frames, 300, 360, -0.2F);
  EXPECT_EQ(count_of(labels(frames), 0, 600, 0), 600);
  // Strong contrary evidence over the same half stride does exchange them.
  set_votes(frames, 300, 360, -0.8F);
  const std::vector<std::uint8_t> near = labels(frames);
  EXPECT_EQ(count_of(near, 304, 364, 1), 60);  // from after one crossing to after the next
  EXPECT_EQ(count_of(near, 0, 304, 0) + count_of(near, 364, 600, 0), 540);
}

TEST(LegLabelling, AGapInTheTrackingFreesTheLabels) {
  // After frames without tracking the chains are new: weak evidence decides.
  std::vector<LegLabelFrame> frames = running(600, 0.5F);
  set_votes(frames, 330, 600, -0.2F);
  for (int i = 320; i < 330; ++i)
    frames[static_cast<std::size_t>(i)].tracked = false;
  const std::vector<std::uint8_t> near = labels(frames);
  EXPECT_EQ(count_of(near, 0, 320, 0), 320);
  EXPECT_EQ(count_of(near, 330, 600, 1), 270);
  // The same weak evidence across crossings alone does not: the gap was needed.
  for (int i = 320; i < 330; ++i)
    frames[static_cast<std::size_t>(i)].tracked = true;
  const std::vector<std::uint8_t> held = labels(frames);
  EXPECT_GT(count_of(held, 330, 600, 0), 0);
}

TEST(LegLabelling, AJumpOfAThighBetweenCrossingsIsWhereTheChainsMayHaveExchanged) {
  // Chain 1 jumps 30 degrees in one frame at 330, between the crossings at
  // 300 and 360, and from there the evidence says it is the near one.
  std::vector<LegLabelFrame> frames = running(600, 0.5F);
  for (int i = 330; i < 345; ++i)
    frames[static_cast<std::size_t>(i)].thigh_rad[1] += 0.52F;
  set_votes(frames, 330, 600, -0.2F);
  const std::vector<std::uint8_t> near = labels(frames);
  EXPECT_EQ(count_of(near, 0, 330, 0), 330);
  EXPECT_EQ(count_of(near, 330, 600, 1), 270);
}

TEST(LegLabelling, SwapsTheSidesOfFramesWhoseLiveLabelDiffers) {
  // Live, chain 1 was taken as near until frame 100; the clip says chain 0.
  std::vector<LegLabelFrame> frames = running(300, 0.5F);
  for (int i = 0; i < 100; ++i)
    frames[static_cast<std::size_t>(i)].live_near_chain = 1;
  std::vector<std::uint8_t> swap(frames.size(), 7);
  ASSERT_TRUE(sides_to_swap(frames, {}, swap).is_ok());
  EXPECT_EQ(count_of(swap, 0, 100, 1), 100);
  EXPECT_EQ(count_of(swap, 100, 300, 0), 200);
}

TEST(LegLabelling, WithoutEvidenceChainZeroIsNear) {
  const std::vector<std::uint8_t> near = labels(running(300, 0.0F));
  EXPECT_EQ(count_of(near, 0, 300, 0), 300);
  std::vector<LegLabelFrame> untracked(50);
  EXPECT_EQ(count_of(labels(untracked), 0, 50, 0), 50);
}

TEST(LegLabelling, RefusesMismatchedSizesAndImpossibleSettings) {
  const std::vector<LegLabelFrame> frames = running(10, 0.5F);
  std::vector<std::uint8_t> near(9);
  EXPECT_FALSE(label_near_chains(frames, {}, near).is_ok());
  near.resize(10);
  LegLabellingConfig bad;
  bad.jump_rad = 0.0F;
  EXPECT_FALSE(label_near_chains(frames, bad, near).is_ok());
  bad = {};
  bad.crossing_exchange_cost = NAN;
  EXPECT_FALSE(label_near_chains(frames, bad, near).is_ok());
}

}  // namespace
}  // namespace stridecam
