// Every NEON kernel of the segmenter against its scalar twin, on random
// inputs and on lengths that exercise the vector body and the scalar tail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "algo/image/bit_mask.hpp"
#include "algo/segment/background_model.hpp"
#include "algo/segment/chroma_model.hpp"
#include "algo/segment/cue_kernels.hpp"
#include "algo/segment/luma_downsampler.hpp"
#include "algo/segment/mask_kernels.hpp"
#include "algo/segment/noise_floor.hpp"

namespace stridecam {
namespace {

constexpr int kLengths[] = {1, 7, 8, 9, 15, 16, 17, 63, 64, 65, 127, 128, 130, 320, 333};

std::vector<std::uint8_t> random_bytes(std::mt19937& rng, int n, int density_percent = 50) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(n));
  std::uniform_int_distribution<int> byte(0, 255), pct(0, 99);
  for (auto& b : v)
    b = density_percent < 0 ? static_cast<std::uint8_t>(byte(rng))
                            : (pct(rng) < density_percent ? 0xFF : 0);
  return v;
}

using RowKernel = void (*)(const std::uint8_t*, const std::uint8_t*, const std::uint8_t*, int,
                           std::uint8_t*);

// A kernel of three input rows against its scalar twin on random rows. With
// `in_place` the output row starts as a random mask that the kernel edits;
// otherwise the two outputs start different, so an unwritten byte shows.
void expect_row_twins(std::uint32_t seed, RowKernel scalar, RowKernel vector, bool in_place) {
  std::mt19937 rng(seed);
  for (int n : kLengths) {
    for (int density : {50, -1}) {
      const auto a = random_bytes(rng, n, density), r = random_bytes(rng, n, density),
                 b = random_bytes(rng, n, density);
      std::vector<std::uint8_t> s(a.size(), 1), v(a.size(), 2);
      if (in_place) s = v = random_bytes(rng, n, 70);
      scalar(a.data(), r.data(), b.data(), n, s.data());
      vector(a.data(), r.data(), b.data(), n, v.data());
      ASSERT_EQ(s, v) << "n=" << n;
    }
  }
}

struct Mixture {
  std::vector<std::int16_t> mean0, limit0, mean1, limit1, weight1;
  MixtureRun run() {
    return {mean0.data(), limit0.data(), mean1.data(), limit1.data(), weight1.data()};
  }
  bool operator==(const Mixture&) const = default;
};

// Model states near the pixel values, so every branch (match 0, match 1,
// no match, shadow, swap) happens often; all within the model's ranges.
Mixture random_mixture(std::mt19937& rng, const std::vector<std::uint8_t>& luma) {
  Mixture m;
  std::uniform_int_distribution<int> offset(-40 * 128, 40 * 128), limit(1, 32767), weight(0, 32767);
  for (std::uint8_t v : luma) {
    m.mean0.push_back(static_cast<std::int16_t>(std::clamp(v * 128 + offset(rng), 0, 32640)));
    m.mean1.push_back(static_cast<std::int16_t>(std::clamp(v * 128 + offset(rng), 0, 32640)));
    m.limit0.push_back(static_cast<std::int16_t>(limit(rng) % 8000));
    m.limit1.push_back(static_cast<std::int16_t>(limit(rng) % 8000));
    m.weight1.push_back(static_cast<std::int16_t>(weight(rng)));
  }
  return m;
}

TEST(SegmentKernels, MixtureUpdateVectorEqualsScalar) {
  std::mt19937 rng(1);
  const std::uint8_t gates[] = {kGateFrozen, kGateIfBackground, kGateOpen};
  // Brightness transforms (gain, offset in luma levels): the offset both
  // pushes dark pixels below 0 and a saturated gain's product past the cap.
  const std::pair<float, float> transforms[] = {
      {0.6F, 20.0F}, {1.0F, 0.0F}, {1.7F, 30.0F}, {1.2F, -64.0F}};
  for (const float time_s : {0.01F, 0.5F, 4.0F, 60.0F}) {
    for (const auto& [gain, offset] : transforms) {
      for (const bool shadows : {false, true}) {
        for (int n : kLengths) {
          const auto luma = random_bytes(rng, n, -1);
          std::vector<std::uint8_t> gate(static_cast<std::size_t>(n));
          for (auto& g : gate)
            g = gates[rng() % 3];
          SegmenterConfig config;
          config.adaptation_time_s = time_s;
          config.absorption_time_s = 4.0F * time_s;
          MixtureParams params = MixtureParams::from(config);
          params.gain_half_q15 = static_cast<std::int16_t>(std::lround(gain * 16384.0F));
          params.offset_q7 = static_cast<std::int16_t>(std::lround(offset * 128.0F));
          Mixture scalar = random_mixture(rng, luma), vector = scalar;
          std::vector<std::uint8_t> fg_scalar(luma.size()), fg_vector(luma.size());
          std::vector<std::uint8_t> contrast_scalar(luma.size()), contrast_vector(luma.size());
          classify_and_update_scalar(luma.data(), gate.data(), scalar.run(), luma.size(), params,
                                     shadows, fg_scalar.data(), contrast_scalar.data());
          classify_and_update_neon(luma.data(), gate.data(), vector.run(), luma.size(), params,
                                   shadows, fg_vector.data(), contrast_vector.data());
          ASSERT_EQ(fg_scalar, fg_vector) << "n=" << n << " time=" << time_s;
          ASSERT_EQ(contrast_scalar, contrast_vector) << "n=" << n << " time=" << time_s;
          ASSERT_TRUE(scalar == vector) << "n=" << n << " time=" << time_s;
        }
      }
    }
  }
}

TEST(SegmentKernels, HalfDownsampleVectorEqualsScalar) {
  std::mt19937 rng(2);
  for (int n : kLengths) {
    const auto a = random_bytes(rng, 2 * n, -1), b = random_bytes(rng, 2 * n, -1);
    std::vector<std::uint8_t> s(static_cast<std::size_t>(n)), v(s.size());
    downsample_half_row_scalar(a.data(), b.data(), s.data(), n);
    downsample_half_row_neon(a.data(), b.data(), v.data(), n);
    ASSERT_EQ(s, v) << "n=" << n;
  }
}

TEST(SegmentKernels, SmoothVectorEqualsScalar) {
  std::mt19937 rng(9);
  for (int n : kLengths) {
    const auto a = random_bytes(rng, n, -1), r = random_bytes(rng, n, -1),
               b = random_bytes(rng, n, -1);
    std::vector<std::uint8_t> scratch(a.size()), s(a.size()), v(a.size());
    smooth_row_scalar(a.data(), r.data(), b.data(), n, scratch.data(), s.data());
    smooth_row_neon(a.data(), r.data(), b.data(), n, scratch.data(), v.data());
    ASSERT_EQ(s, v) << "n=" << n;
  }
  // One bright pixel spreads with weights 4/16, 2/16, 1/16.
  std::vector<std::uint8_t> zeros(40, 0), spike(40, 0), out(40), scratch(40);
  spike[20] = 160;
  smooth_row_neon(zeros.data(), spike.data(), zeros.data(), 40, scratch.data(), out.data());
  EXPECT_EQ(out[20], 40);  // 160 * 2 * 2 / 16
  EXPECT_EQ(out[21], 20);
  EXPECT_EQ(out[22], 0);
}

TEST(SegmentKernels, PackVectorEqualsPackMask) {
  std::mt19937 rng(3);
  for (int n : kLengths) {
    for (int density : {0, 10, 50, 100, -1}) {
      const auto bytes = random_bytes(rng, n, density);
      std::vector<std::uint64_t> expected(BitMaskView::words_for(n, 1), 0),
          got(expected.size(), ~0ULL);
      pack_mask({bytes.data(), n, 1, n}, BitMaskView::over(expected, n, 1));
      pack_mask_row_neon(bytes.data(), n, got.data(), static_cast<int>(got.size()));
      ASSERT_EQ(expected, got) << "n=" << n;
    }
  }
}

TEST(SegmentKernels, UnpackVectorEqualsScalarAndInvertsPack) {
  std::mt19937 rng(4);
  for (int n : kLengths) {
    const auto bytes = random_bytes(rng, n, 50);
    std::vector<std::uint64_t> words(BitMaskView::words_for(n, 1));
    pack_mask_row_neon(bytes.data(), n, words.data(), static_cast<int>(words.size()));
    std::vector<std::uint8_t> s(bytes.size(), 7), v(bytes.size(), 9);
    unpack_mask_row_scalar(words.data(), n, s.data());
    unpack_mask_row_neon(words.data(), n, v.data());
    ASSERT_EQ(s, v) << "n=" << n;
    ASSERT_EQ(s, bytes) << "n=" << n;
  }
}

TEST(SegmentKernels, BrighterVectorEqualsScalar) {
  std::mt19937 rng(11);
  for (int n : kLengths) {
    const auto luma = random_bytes(rng, n, -1), background = random_bytes(rng, n, -1);
    std::vector<std::uint8_t> s(luma.size(), 1), v(luma.size(), 2);
    brighter_row_scalar(luma.data(), background.data(), n, s.data());
    brighter_row_neon(luma.data(), background.data(), n, v.data());
    ASSERT_EQ(s, v) << "n=" << n;
    for (std::size_t i = 0; i < luma.size(); ++i)
      ASSERT_EQ(s[i], luma[i] > background[i] ? 0xFF : 0);
  }
}

TEST(SegmentKernels, FringeRejectionVectorEqualsScalar) {
  std::mt19937 rng(10);
  for (int n : kLengths) {
    for (int density : {50, -1}) {
      for (const int sixteenths : {0, 8, 10, 16}) {
        const auto ratio = static_cast<std::uint8_t>(sixteenths);
        std::vector<std::uint8_t> c[3], b[3];
        for (int r = 0; r < 3; ++r) {
          c[r] = random_bytes(rng, n, density);
          b[r] = random_bytes(rng, n, 50);
        }
        std::vector<std::uint8_t> s = random_bytes(rng, n, 70);
        std::vector<std::uint8_t> v = s;
        const ThreeRows contrast{c[0].data(), c[1].data(), c[2].data()};
        const ThreeRows brighter{b[0].data(), b[1].data(), b[2].data()};
        reject_fringe_row_scalar(contrast, brighter, n, ratio, s.data());
        reject_fringe_row_neon(contrast, brighter, n, ratio, v.data());
        ASSERT_EQ(s, v) << "n=" << n << " ratio=" << int{ratio};
      }
    }
  }
}

constexpr std::uint8_t kHalf = 8;  // sixteenths

TEST(SegmentKernels, FringeRejectionDropsTheSpreadOfAStepOnly) {
  // A smoothed step of 40 half-levels: 0, 10, 30, 40, 40 (the fringe carries a quarter).
  const std::vector<std::uint8_t> contrast = {0, 0, 10, 30, 40, 40, 40, 40};
  const std::vector<std::uint8_t> darker(8, 0), brighter(8, 0xFF);
  for (const auto* side : {&darker, &brighter}) {
    std::vector<std::uint8_t> fg = {0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    const ThreeRows c{contrast.data(), contrast.data(), contrast.data()};
    const ThreeRows b{side->data(), side->data(), side->data()};
    reject_fringe_row_neon(c, b, 8, kHalf, fg.data());
    EXPECT_EQ(fg, (std::vector<std::uint8_t>{0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}));
  }
  // A faint region with no fringe keeps every pixel.
  const std::vector<std::uint8_t> faint = {0, 5, 6, 4, 7, 5, 6, 0};
  std::vector<std::uint8_t> all(8, 0xFF);
  const ThreeRows f{faint.data(), faint.data(), faint.data()};
  const ThreeRows d{darker.data(), darker.data(), darker.data()};
  reject_fringe_row_neon(f, d, 8, kHalf, all.data());
  EXPECT_EQ(all, std::vector<std::uint8_t>(8, 0xFF));
  // A stricter ratio drops a pixel with half the step beside a full one.
  const std::vector<std::uint8_t> half_step = {0, 0, 20, 40, 40, 40, 40, 40};
  const ThreeRows h{half_step.data(), half_step.data(), half_step.data()};
  for (const std::uint8_t ratio : {std::uint8_t{8}, std::uint8_t{10}}) {
    std::vector<std::uint8_t> fg = {0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    reject_fringe_row_neon(h, d, 8, ratio, fg.data());
    EXPECT_EQ(fg[2], ratio == 8 ? 0xFF : 0) << "ratio " << int{ratio};
  }
}

TEST(SegmentKernels, FringeRejectionKeepsALightPartBesideADarkOne) {
  // A white shoe's upper (a little brighter than the wall: contrast 12)
  // beside its dark sole (much darker: contrast 130) is no fringe of the sole.
  const std::vector<std::uint8_t> contrast = {0, 130, 130, 12, 12, 12, 0, 0};
  const std::vector<std::uint8_t> side = {0, 0, 0, 0xFF, 0xFF, 0xFF, 0, 0};
  std::vector<std::uint8_t> fg = {0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0, 0};
  const ThreeRows c{contrast.data(), contrast.data(), contrast.data()};
  const ThreeRows b{side.data(), side.data(), side.data()};
  reject_fringe_row_neon(c, b, 8, kHalf, fg.data());
  EXPECT_EQ(fg, (std::vector<std::uint8_t>{0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0, 0}));
  // The same upper darker than the wall is the sole's fringe where it touches it.
  const std::vector<std::uint8_t> dark(8, 0);
  std::vector<std::uint8_t> fg2 = {0, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0, 0};
  reject_fringe_row_neon(c, {dark.data(), dark.data(), dark.data()}, 8, kHalf, fg2.data());
  EXPECT_EQ(fg2, (std::vector<std::uint8_t>{0, 0xFF, 0xFF, 0, 0xFF, 0xFF, 0, 0}));
}

TEST(SegmentKernels, GradientVectorEqualsScalar) {
  expect_row_twins(13, gradient_row_scalar, gradient_row_neon, false);
  const std::uint8_t above[4] = {0, 10, 0, 0}, row[4] = {3, 0, 9, 0}, below[4] = {0, 4, 0, 0};
  std::uint8_t out[4];
  gradient_row_neon(above, row, below, 4, out);
  EXPECT_EQ(out[1], 6 + 6);  // |9 - 3| + |4 - 10|
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[3], 0);
}

// The row just below a dark sole, over the deck's edge (wall 190 above it,
// deck 105 below): the central difference reads the sole and the deck and
// calls the uncovered wall pixel plain; the two-sided test keeps it
// background. A plain shoe over a textured ramp is a cue both ways.
TEST(SegmentKernels, TwoSidedTextureCueIgnoresAnEdgeBesideThePixel) {
  constexpr int kCount = 8;
  auto row_of = [](std::uint8_t v) { return std::vector<std::uint8_t>(kCount + 2, v); };
  const auto wall = row_of(190), deck = row_of(105), sole = row_of(77), shaded_deck = row_of(100);
  std::vector<std::uint8_t> scratch(4 * kCount + 4), central_edges(kCount + 2),
      background_edges(kCount + 2);
  const std::uint8_t min_drop = 5;

  gradient_row_neon(sole.data(), wall.data(), shaded_deck.data(), kCount + 2, central_edges.data());
  gradient_row_neon(wall.data(), wall.data(), deck.data(), kCount + 2, background_edges.data());
  std::vector<std::uint8_t> central(kCount, 0);
  texture_cue_row_neon(background_edges.data() + 1, central_edges.data() + 1, kCount, min_drop,
                       central.data());
  EXPECT_EQ(central, std::vector<std::uint8_t>(kCount, 0xFF));  // the artifact
  std::vector<std::uint8_t> two_sided(kCount, 0);
  two_sided_texture_cue_row_neon({sole.data() + 1, wall.data() + 1, shaded_deck.data() + 1},
                                 {wall.data() + 1, wall.data() + 1, deck.data() + 1}, kCount,
                                 min_drop, scratch.data(), two_sided.data());
  EXPECT_EQ(two_sided, std::vector<std::uint8_t>(kCount, 0));

  const auto ramp_above = row_of(100), ramp = row_of(140), ramp_below = row_of(180),
             shoe = row_of(120);
  std::vector<std::uint8_t> covered(kCount, 0);
  covered[3] = 0x7F;  // bytes already set are kept (OR)
  two_sided_texture_cue_row_neon({shoe.data() + 1, shoe.data() + 1, shoe.data() + 1},
                                 {ramp_above.data() + 1, ramp.data() + 1, ramp_below.data() + 1},
                                 kCount, min_drop, scratch.data(), covered.data());
  EXPECT_EQ(covered, std::vector<std::uint8_t>(kCount, 0xFF));
}

TEST(SegmentKernels, TwoSidedTextureCueVectorEqualsScalar) {
  std::mt19937 rng(13);
  for (int n : kLengths) {
    for (const int drop : {1, 5, 60}) {
      std::vector<std::vector<std::uint8_t>> rows;
      for (int r = 0; r < 6; ++r)
        rows.push_back(random_bytes(rng, n + 2, -1));
      const auto fg = random_bytes(rng, n, 30);
      auto s = fg, v = fg;
      std::vector<std::uint8_t> scratch(4 * static_cast<std::size_t>(n) + 4);
      const ThreeRows luma{rows[0].data() + 1, rows[1].data() + 1, rows[2].data() + 1};
      const ThreeRows background{rows[3].data() + 1, rows[4].data() + 1, rows[5].data() + 1};
      const auto min_drop = static_cast<std::uint8_t>(drop);
      two_sided_texture_cue_row_scalar(luma, background, n, min_drop, scratch.data(), s.data());
      two_sided_texture_cue_row_neon(luma, background, n, min_drop, scratch.data(), v.data());
      EXPECT_EQ(s, v) << "n=" << n << " drop=" << drop;
    }
  }
}

TEST(SegmentKernels, TextureCueVectorEqualsScalar) {
  std::mt19937 rng(11);
  for (int n : kLengths) {
    for (const int drop : {1, 5, 200}) {
      const auto min_drop = static_cast<std::uint8_t>(drop);
      const auto background = random_bytes(rng, n, -1), edges = random_bytes(rng, n, -1);
      const auto fg = random_bytes(rng, n, 30);
      auto s = fg, v = fg;
      texture_cue_row_scalar(background.data(), edges.data(), n, min_drop, s.data());
      texture_cue_row_neon(background.data(), edges.data(), n, min_drop, v.data());
      ASSERT_EQ(s, v) << "n=" << n;
    }
  }
  // Grain of 12 that the frame shows as 4 is covered (12 - 1.5 * 4 = 6 >= 5);
  // shown as 6 it is not (12 - 9 = 3).
  const std::uint8_t background[2] = {12, 12}, edges[2] = {4, 6};
  std::uint8_t fg[2] = {0, 0};
  texture_cue_row_neon(background, edges, 2, 5, fg);
  EXPECT_EQ(fg[0], 0xFF);
  EXPECT_EQ(fg[1], 0);
}

TEST(SegmentKernels, MeanToLumaVectorEqualsScalar) {
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> q7(0, 32767);
  for (int n : kLengths) {
    std::vector<std::int16_t> mean(static_cast<std::size_t>(n));
    for (auto& m : mean)
      m = static_cast<std::int16_t>(q7(rng));
    mean[0] = 32767;  // rounds past 255: clamped
    std::vector<std::uint8_t> s(mean.size()), v(mean.size());
    mean_to_luma_row_scalar(mean.data(), n, s.data());
    mean_to_luma_row_neon(mean.data(), n, v.data());
    ASSERT_EQ(s, v) << "n=" << n;
    ASSERT_EQ(s[0], 255);
  }
}

TEST(SegmentKernels, KeepAboveFloorVectorEqualsScalar) {
  std::mt19937 rng(21);
  for (int n : kLengths) {
    const auto contrast = random_bytes(rng, n, -1), floor = random_bytes(rng, n, -1);
    const auto mask = random_bytes(rng, n, 60);
    std::vector<std::uint8_t> s = mask, v = mask;
    keep_above_floor_row_scalar(contrast.data(), floor.data(), n, s.data());
    keep_above_floor_row_neon(contrast.data(), floor.data(), n, v.data());
    ASSERT_EQ(s, v) << "n=" << n;
    for (std::size_t i = 0; i < s.size(); ++i)
      ASSERT_EQ(s[i], contrast[i] >= floor[i] ? mask[i] : 0);
  }
}

TEST(SegmentKernels, ChromaVectorEqualsScalarOverManyFrames) {
  std::mt19937 rng(22);
  std::uniform_int_distribution<int> gain(64, 255), offset(-16320, 16320), limit(0, 4000);
  for (int n : kLengths) {
    const auto size = static_cast<std::size_t>(n);
    std::vector<std::int16_t> mu(size), mv(size), lim(size);
    for (std::size_t i = 0; i < size; ++i) {
      mu[i] = static_cast<std::int16_t>(offset(rng));
      mv[i] = static_cast<std::int16_t>(offset(rng));
      lim[i] = static_cast<std::int16_t>(limit(rng));
    }
    std::vector<std::int16_t> su = mu, sv = mv, vu = mu, vv = mv;
    for (int frame = 0; frame < 20; ++frame) {
      ChromaParams p;
      p.gain_q7 = static_cast<std::int16_t>(gain(rng));
      p.rate_q15 = static_cast<std::int16_t>(1 + frame * 800);
      p.limit_min_q6 = static_cast<std::int16_t>(frame * 40);
      const auto u = random_bytes(rng, n, -1), v = random_bytes(rng, n, -1);
      auto g = random_bytes(rng, n, -1), floor = random_bytes(rng, n, -1);
      for (auto& b : g)
        b = b < 85 ? kGateFrozen : b < 170 ? kGateIfBackground : kGateOpen;
      const auto mask = random_bytes(rng, n, 30);
      std::vector<std::uint8_t> sf = mask, vf = mask, sc(size, 1), vc(size, 2);
      classify_chroma_scalar(u.data(), v.data(), g.data(), floor.data(),
                             {su.data(), sv.data(), lim.data()}, size, p, sf.data(), sc.data());
      classify_chroma_neon(u.data(), v.data(), g.data(), floor.data(),
                           {vu.data(), vv.data(), lim.data()}, size, p, vf.data(), vc.data());
      ASSERT_EQ(sf, vf) << "n=" << n << " frame " << frame;
      ASSERT_EQ(sc, vc) << "n=" << n << " frame " << frame;
      ASSERT_EQ(su, vu) << "n=" << n << " frame " << frame;
      ASSERT_EQ(sv, vv) << "n=" << n << " frame " << frame;
      for (std::size_t i = 0; i < size; ++i) {
        if (mask[i] != 0) {
          ASSERT_EQ(sf[i], 0xFF);  // colour only adds to what luma found
        }
      }
    }
  }
}

}  // namespace
}  // namespace stridecam
