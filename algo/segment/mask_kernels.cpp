#include "algo/segment/mask_kernels.hpp"

#include <algorithm>
#include <cstdlib>

#include "algo/core/neon.hpp"

namespace stridecam {
namespace {

// Bit weights 1, 2, 4, ... 128 twice: AND with a 0xFF/0 byte mask, then three
// pairwise additions fold each group of 8 bytes into one byte of bits.
constexpr std::uint8_t kBitWeights[16] = {1, 2, 4, 8, 16, 32, 64, 128, 1, 2, 4, 8, 16, 32, 64, 128};

std::uint64_t pack_word_scalar(const std::uint8_t* bytes, int n) {
  std::uint64_t word = 0;
  for (int i = 0; i < n; ++i)
    word |= static_cast<std::uint64_t>(bytes[i] != 0) << i;
  return word;
}

}  // namespace

void pack_mask_row_neon(const std::uint8_t* bytes, int width, std::uint64_t* words,
                        int word_count) {
  const uint8x16_t weights = vld1q_u8(kBitWeights);
  int w = 0;
  for (; w < word_count && (w + 1) * 64 <= width; ++w) {
    const std::uint8_t* p = bytes + w * 64;
    const uint8x16_t a0 = vandq_u8(vtstq_u8(vld1q_u8(p), vld1q_u8(p)), weights);
    const uint8x16_t a1 = vandq_u8(vtstq_u8(vld1q_u8(p + 16), vld1q_u8(p + 16)), weights);
    const uint8x16_t a2 = vandq_u8(vtstq_u8(vld1q_u8(p + 32), vld1q_u8(p + 32)), weights);
    const uint8x16_t a3 = vandq_u8(vtstq_u8(vld1q_u8(p + 48), vld1q_u8(p + 48)), weights);
    const uint8x16_t folded = vpaddq_u8(vpaddq_u8(a0, a1), vpaddq_u8(a2, a3));
    words[w] = vgetq_lane_u64(vreinterpretq_u64_u8(vpaddq_u8(folded, folded)), 0);
  }
  for (; w < word_count; ++w) {
    const int n = std::clamp(width - w * 64, 0, 64);
    words[w] = pack_word_scalar(bytes + w * 64, n);
  }
}

void unpack_mask_row_scalar(const std::uint64_t* words, int width, std::uint8_t* bytes) {
  for (int x = 0; x < width; ++x)
    bytes[x] = ((words[x >> 6] >> (x & 63)) & 1U) ? 0xFF : 0;
}

void unpack_mask_row_neon(const std::uint64_t* words, int width, std::uint8_t* bytes) {
  const uint8x16_t weights = vld1q_u8(kBitWeights);
  // Byte k of the word, spread over 8 lanes: lanes 0-7 take byte 2j, 8-15 byte 2j+1.
  constexpr std::uint8_t kSpread[4][16] = {{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1},
                                           {2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3},
                                           {4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5},
                                           {6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7}};
  int w = 0;
  for (; (w + 1) * 64 <= width; ++w) {
    const uint8x16_t word = vreinterpretq_u8_u64(vdupq_n_u64(words[w]));
    for (int j = 0; j < 4; ++j) {
      const uint8x16_t spread = vqtbl1q_u8(word, vld1q_u8(kSpread[j]));
      vst1q_u8(bytes + w * 64 + j * 16, vtstq_u8(spread, weights));
    }
  }
  const int done = w * 64;
  if (done < width) {
    const std::uint64_t rest = words[w];
    for (int x = done; x < width; ++x)
      bytes[x] = ((rest >> (x - done)) & 1U) ? 0xFF : 0;
  }
}

}  // namespace stridecam
