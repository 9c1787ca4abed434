// Every NEON kernel of the segmenter against its scalar twin, on random
// inputs and on lengths that exercise the vector body and the scalar tail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "algo/image/bit_mask.hpp"
#include "algo/segment/background_model.hpp"
#include "algo/segment/distance_transform.hpp"
#include "algo/segment/luma_downsampler.hpp"
#include "algo/segment/mask_kernels.hpp"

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
  for (const float time_s : {0.01F, 0.5F, 4.0F, 60.0F}) {
    for (const float gain : {0.6F, 1.0F, 1.7F}) {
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
          Mixture scalar = random_mixture(rng, luma), vector = scalar;
          std::vector<std::uint8_t> fg_scalar(luma.size()), fg_vector(luma.size());
          classify_and_update_scalar(luma.data(), gate.data(), scalar.run(), luma.size(), params,
                                     shadows, fg_scalar.data());
          classify_and_update_neon(luma.data(), gate.data(), vector.run(), luma.size(), params,
                                   shadows, fg_vector.data());
          ASSERT_EQ(fg_scalar, fg_vector) << "n=" << n << " time=" << time_s;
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

TEST(SegmentKernels, SobelVectorEqualsScalar) {
  std::mt19937 rng(5);
  for (int n : kLengths) {
    for (int density : {50, -1}) {
      const auto a = random_bytes(rng, n, density), r = random_bytes(rng, n, density),
                 b = random_bytes(rng, n, density);
      std::vector<std::uint8_t> s(a.size(), 1), v(a.size(), 2);
      sobel_row_scalar(a.data(), r.data(), b.data(), n, s.data());
      sobel_row_neon(a.data(), r.data(), b.data(), n, v.data());
      ASSERT_EQ(s, v) << "n=" << n;
    }
  }
}

TEST(SegmentKernels, SobelFindsAVerticalStepOnBothSides) {
  std::vector<std::uint8_t> row(20, 0);
  for (int x = 10; x < 20; ++x)
    row[static_cast<std::size_t>(x)] = 255;
  std::vector<std::uint8_t> out(20);
  sobel_row_neon(row.data(), row.data(), row.data(), 20, out.data());
  for (int x = 0; x < 20; ++x)
    EXPECT_EQ(out[static_cast<std::size_t>(x)], (x == 9 || x == 10) ? 255 : 0) << x;
}

TEST(SegmentKernels, AndVectorEqualsScalar) {
  std::mt19937 rng(6);
  for (int n : kLengths) {
    const auto a = random_bytes(rng, n, -1), b = random_bytes(rng, n, 50);
    std::vector<std::uint8_t> s(a.size()), v(a.size());
    and_bytes_scalar(a.data(), b.data(), n, s.data());
    and_bytes_neon(a.data(), b.data(), n, v.data());
    ASSERT_EQ(s, v);
    ASSERT_EQ(s, v);
  }
}

TEST(SegmentKernels, ChamferKernelsVectorEqualScalar) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> dist(0, kChamferFar);
  for (int n : kLengths) {
    std::vector<std::uint16_t> nb(static_cast<std::size_t>(n)), row(nb.size());
    for (auto& d : nb)
      d = static_cast<std::uint16_t>(rng() % 4 == 0 ? kChamferFar : dist(rng) % 900);
    for (auto& d : row)
      d = static_cast<std::uint16_t>(rng() % 4 == 0 ? kChamferFar : dist(rng) % 900);
    auto s = row, v = row;
    chamfer_from_row_scalar(nb.data(), s.data(), n);
    chamfer_from_row_neon(nb.data(), v.data(), n);
    ASSERT_EQ(s, v) << "n=" << n;
    std::vector<std::uint8_t> ps(row.size()), pv(row.size());
    chamfer_to_pixels_row_scalar(row.data(), n, ps.data());
    chamfer_to_pixels_row_neon(row.data(), n, pv.data());
    ASSERT_EQ(ps, pv) << "n=" << n;
    const auto edges = random_bytes(rng, n, 20);
    chamfer_init_row_scalar(edges.data(), s.data(), n);
    chamfer_init_row_neon(edges.data(), v.data(), n);
    ASSERT_EQ(s, v) << "n=" << n;
  }
}

}  // namespace
}  // namespace stridecam
