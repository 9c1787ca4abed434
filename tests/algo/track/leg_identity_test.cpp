#include "algo/track/leg_identity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algo/body/proportional_model.hpp"
#include "algo/track/contract_angles.hpp"

namespace stridecam {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;

// Legs crossing (thighs +-8 degrees); the near leg is painted over the far
// one, brighter, as on a real side view where the far leg is in shadow.
struct CrossingScene {
  explicit CrossingScene(int near_chain, float thigh_rad = 0.14F) {
    ProportionalModelSpec spec;
    spec.stature_px = 118;
    spec.floor_below_hip_px = {160, 172};
    spec.width_px = kWidth;
    spec.height_px = kHeight;
    EXPECT_TRUE(cost.configure(kWidth, kHeight).is_ok());
    cost.set_model(proportional_body_model(spec));
    pose.rotation_rad[index_of(BodySegment::kRightThigh)] = -thigh_rad;
    pose.rotation_rad[index_of(BodySegment::kRightShank)] = 0.10F;
    pose.rotation_rad[index_of(BodySegment::kLeftThigh)] = thigh_rad;
    pose.rotation_rad[index_of(BodySegment::kLeftShank)] = 0.30F;
    std::vector<std::uint64_t> words(BitMaskView::words_for(kWidth, kHeight));
    const BitMaskView bits = BitMaskView::over(words, kWidth, kHeight);
    silhouette.assign(kWidth * kHeight, 0);
    luma.assign(kWidth * kHeight, 30);
    const int far_chain = 1 - near_chain;
    const BodySegment rest[] = {BodySegment::kTrunk, BodySegment::kPelvis};
    paint(rest, 2, 150, bits);
    const BodySegment far[] = {kLegChain[far_chain][0], kLegChain[far_chain][1],
                               kLegChain[far_chain][2]};
    paint(far, 3, 100, bits);
    const BodySegment near[] = {kLegChain[near_chain][0], kLegChain[near_chain][1],
                                kLegChain[near_chain][2]};
    paint(near, 3, 200, bits);
    cost.set_silhouette({silhouette.data(), kWidth, kHeight, kWidth});
  }
  void paint(const BodySegment* segments, int n, std::uint8_t grey, const BitMaskView& bits) {
    RowRange rows;
    cost.draw_segments(pose, std::span<const BodySegment>(segments, static_cast<std::size_t>(n)),
                       bits, &rows);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        if (!bits.get(x, y)) continue;
        luma[y * kWidth + x] = grey;
        silhouette[y * kWidth + x] = 255;
      }
    }
  }
  ConstGrayView luma_view() const { return {luma.data(), kWidth, kHeight, kWidth}; }

  PoseCost cost;
  BodyPose pose;
  std::vector<std::uint8_t> silhouette, luma;
};

TEST(LegIdentity, TheOccludingLegIsTheNearOne) {
  for (int near_chain = 0; near_chain < 2; ++near_chain) {
    CrossingScene scene(near_chain);
    LegIdentityResolver resolver;
    ASSERT_TRUE(resolver.configure(kWidth, kHeight, 120.0F, 1.0F).is_ok());
    for (int f = 0; f < 10 && !resolver.decided(); ++f) {
      const OcclusionScore s = resolver.observe(scene.cost, scene.pose, scene.luma_view());
      EXPECT_GT(s.pixels[0], LegIdentityResolver::kMinOutlinePixels);
      EXPECT_GT(s.mean_gradient[near_chain], s.mean_gradient[1 - near_chain]);
    }
    EXPECT_TRUE(resolver.decided());
    EXPECT_EQ(resolver.near_chain(), near_chain);
  }
}

// Evidence is remembered for a second: a contrary quarter stride (a wrong
// burst once a stride turned the labels over on dev clips) leaves the
// decision alone, while evidence that stays contrary turns it over.
TEST(LegIdentity, AShortContraryBurstDoesNotTurnTheDecisionOver) {
  CrossingScene near0(0), near1(1);
  LegIdentityResolver resolver;
  ASSERT_TRUE(resolver.configure(kWidth, kHeight, 120.0F, 1.0F).is_ok());
  for (int f = 0; f < 240; ++f)
    resolver.observe(near0.cost, near0.pose, near0.luma_view());
  ASSERT_TRUE(resolver.decided());
  ASSERT_EQ(resolver.near_chain(), 0);
  for (int f = 0; f < 30; ++f) {
    resolver.observe(near1.cost, near1.pose, near1.luma_view());
    ASSERT_EQ(resolver.near_chain(), 0) << "contrary frame " << f;
  }
  for (int f = 0; f < 300 && resolver.near_chain() == 0; ++f)
    resolver.observe(near1.cost, near1.pose, near1.luma_view());
  EXPECT_EQ(resolver.near_chain(), 1);
}

// Where the legs come together the optimiser can exchange the chains, so the
// evidence gathered before counts for little: a few frames after decide.
TEST(LegIdentity, LegsTogetherHoldTheEvidenceNearTheDecision) {
  CrossingScene near0(0), together(0, 0.0F);
  ASSERT_TRUE(LegIdentityResolver::legs_together(together.pose));
  ASSERT_FALSE(LegIdentityResolver::legs_together(near0.pose));
  LegIdentityResolver resolver;
  ASSERT_TRUE(resolver.configure(kWidth, kHeight, 120.0F, 1.0F).is_ok());
  for (int f = 0; f < 240; ++f)
    resolver.observe(near0.cost, near0.pose, near0.luma_view());
  ASSERT_GT(resolver.evidence(), 3.0F * LegIdentityResolver::kTogetherEvidence);
  resolver.observe(together.cost, together.pose, together.luma_view());
  EXPECT_LE(std::fabs(resolver.evidence()), LegIdentityResolver::kTogetherEvidence + 1.0F);
  EXPECT_EQ(resolver.near_chain(), 0);
}

TEST(LegIdentity, RefusesAMemoryOrFrameRateOfZero) {
  LegIdentityResolver resolver;
  EXPECT_FALSE(resolver.configure(kWidth, kHeight, 0.0F, 1.0F).is_ok());
  EXPECT_FALSE(resolver.configure(kWidth, kHeight, 120.0F, 0.0F).is_ok());
}

// Legs wide apart: no outline of one runs inside the other below the hips,
// but the near leg is the brighter (the far one is in its shadow).
TEST(LegIdentity, TheBrighterLegIsTheNearOneWhenShadingCounts) {
  for (int near_chain = 0; near_chain < 2; ++near_chain) {
    CrossingScene scene(near_chain, 0.6F);
    LegIdentityResolver resolver;
    ASSERT_TRUE(resolver.configure(kWidth, kHeight, 120.0F, 1.0F, 2.0F).is_ok());
    for (int f = 0; f < 10; ++f) {
      const OcclusionScore s = resolver.observe(scene.cost, scene.pose, scene.luma_view());
      EXPECT_GT(s.thigh_luma[near_chain], s.thigh_luma[1 - near_chain]);
      EXPECT_GT(s.shank_luma[near_chain], s.shank_luma[1 - near_chain]);
      EXPECT_GT(near_chain == 0 ? s.shading : -s.shading, 0.3F);
    }
    EXPECT_TRUE(resolver.decided());
    EXPECT_EQ(resolver.near_chain(), near_chain);
  }
}

TEST(LegIdentity, ShadingIsNotMeasuredAtWeightZero) {
  CrossingScene scene(1, 0.6F);
  LegIdentityResolver resolver;
  ASSERT_TRUE(resolver.configure(kWidth, kHeight, 120.0F, 1.0F, 0.0F).is_ok());
  for (int f = 0; f < 10; ++f) {
    const OcclusionScore s = resolver.observe(scene.cost, scene.pose, scene.luma_view());
    EXPECT_EQ(s.shading, 0.0F);
    EXPECT_EQ(s.thigh_luma[0], 0.0F);
  }
}

TEST(LegIdentity, NoLumaNoDecision) {
  CrossingScene scene(0);
  LegIdentityResolver resolver;
  ASSERT_TRUE(resolver.configure(kWidth, kHeight, 120.0F, 1.0F).is_ok());
  for (int f = 0; f < 10; ++f)
    resolver.observe(scene.cost, scene.pose, {});
  EXPECT_FALSE(resolver.decided());
  EXPECT_EQ(resolver.near_chain(), 0);
}

TEST(LegIdentity, ContinuityPrefersTheSwapOnlyWhenClearlyBetter) {
  BodyPose predicted;
  predicted.rotation_rad[index_of(BodySegment::kRightThigh)] = 0.5F;
  predicted.rotation_rad[index_of(BodySegment::kLeftThigh)] = -0.5F;
  BodyPose swapped = with_legs_swapped(predicted);
  EXPECT_TRUE(LegIdentityResolver::prefers_swap(swapped, predicted));
  EXPECT_FALSE(LegIdentityResolver::prefers_swap(predicted, predicted));
}

TEST(SidesSwapped, ExchangesEveryLegAngle) {
  SegmentAngles a;
  a.trunk_deg = 5;
  a.thigh_deg[kRight] = 20;
  a.shank_deg[kLeft] = -40;
  a.foot_deg[kRight] = 90;
  const SegmentAngles b = with_sides_swapped(a);
  EXPECT_EQ(b.trunk_deg, 5);
  EXPECT_EQ(b.thigh_deg[kLeft], 20);
  EXPECT_EQ(b.shank_deg[kRight], -40);
  EXPECT_EQ(b.foot_deg[kLeft], 90);
}

}  // namespace
}  // namespace stridecam
