#include "algo/segment/cue_kernels.hpp"

#include <algorithm>
#include <cstdlib>

#include "algo/core/neon.hpp"

namespace stridecam {

void brighter_row_scalar(const std::uint8_t* luma, const std::uint8_t* background, int count,
                         std::uint8_t* out) {
  for (int i = 0; i < count; ++i)
    out[i] = luma[i] > background[i] ? 0xFF : 0;
}

void brighter_row_neon(const std::uint8_t* luma, const std::uint8_t* background, int count,
                       std::uint8_t* out) {
  int i = 0;
  for (; i + 16 <= count; i += 16)
    vst1q_u8(out + i, vcgtq_u8(vld1q_u8(luma + i), vld1q_u8(background + i)));
  brighter_row_scalar(luma + i, background + i, count - i, out + i);
}

void reject_fringe_row_scalar(ThreeRows contrast, ThreeRows brighter, int width,
                              std::uint8_t ratio_sixteenths, std::uint8_t* foreground) {
  const std::uint8_t* c[3] = {contrast.above, contrast.row, contrast.below};
  const std::uint8_t* b[3] = {brighter.above, brighter.row, brighter.below};
  for (int x = 1; x + 1 < width; ++x) {
    int largest = 0;
    for (int r = 0; r < 3; ++r) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (b[r][x + dx] == brighter.row[x]) largest = std::max(largest, int{c[r][x + dx]});
      }
    }
    if (16 * contrast.row[x] < ratio_sixteenths * largest) foreground[x] = 0;
  }
}

namespace {

// Contrast of one neighbour, 0 where it lies on the other side of the background.
inline uint8x16_t same_side_contrast(const std::uint8_t* contrast, const std::uint8_t* brighter,
                                     int x, uint8x16_t centre_brighter) {
  return vandq_u8(vld1q_u8(contrast + x), vceqq_u8(vld1q_u8(brighter + x), centre_brighter));
}

// The fringe test for the 16 pixels from x (x >= 1, x + 17 <= width).
inline void reject_fringe_16(ThreeRows contrast, ThreeRows brighter, int x, uint8x8_t ratio,
                             std::uint8_t* foreground) {
  const uint8x16_t fg = vld1q_u8(foreground + x);
  const uint64x2_t any = vreinterpretq_u64_u8(fg);
  if ((vgetq_lane_u64(any, 0) | vgetq_lane_u64(any, 1)) == 0) return;  // most of a frame
  const uint8x16_t side = vld1q_u8(brighter.row + x);
  const std::uint8_t* c[3] = {contrast.above, contrast.row, contrast.below};
  const std::uint8_t* b[3] = {brighter.above, brighter.row, brighter.below};
  uint8x16_t largest = vdupq_n_u8(0);
  for (int r = 0; r < 3; ++r) {
    for (int dx = -1; dx <= 1; ++dx)
      largest = vmaxq_u8(largest, same_side_contrast(c[r], b[r], x + dx, side));
  }
  const uint8x16_t centre = vld1q_u8(contrast.row + x);
  // 16 c < ratio x largest, in 16 bits.
  const uint16x8_t low =
      vcltq_u16(vshll_n_u8(vget_low_u8(centre), 4), vmull_u8(vget_low_u8(largest), ratio));
  const uint16x8_t high =
      vcltq_u16(vshll_n_u8(vget_high_u8(centre), 4), vmull_u8(vget_high_u8(largest), ratio));
  const uint8x16_t fringe = vcombine_u8(vmovn_u16(low), vmovn_u16(high));
  vst1q_u8(foreground + x, vbicq_u8(fg, fringe));
}

}  // namespace

void reject_fringe_row_neon(ThreeRows contrast, ThreeRows brighter, int width,
                            std::uint8_t ratio_sixteenths, std::uint8_t* foreground) {
  if (width < 18) {
    reject_fringe_row_scalar(contrast, brighter, width, ratio_sixteenths, foreground);
    return;
  }
  const uint8x8_t ratio = vdup_n_u8(ratio_sixteenths);
  // Reads reach x + 16, so stop 17 short of the row's end; the last pixels
  // are one more block that overlaps the previous (clearing is idempotent).
  int x = 1;
  for (; x + 17 <= width; x += 16)
    reject_fringe_16(contrast, brighter, x, ratio, foreground);
  if (x + 1 < width) reject_fringe_16(contrast, brighter, width - 17, ratio, foreground);
}

void gradient_row_scalar(const std::uint8_t* above, const std::uint8_t* row,
                         const std::uint8_t* below, int width, std::uint8_t* out) {
  if (width <= 0) return;
  out[0] = 0;
  for (int x = 1; x + 1 < width; ++x)
    out[x] = static_cast<std::uint8_t>(
        std::min(255, std::abs(row[x + 1] - row[x - 1]) + std::abs(below[x] - above[x])));
  if (width > 1) out[width - 1] = 0;
}

void gradient_row_neon(const std::uint8_t* above, const std::uint8_t* row,
                       const std::uint8_t* below, int width, std::uint8_t* out) {
  if (width < 18) {
    gradient_row_scalar(above, row, below, width, out);
    return;
  }
  const auto block = [&](int x) {
    const uint8x16_t across = vabdq_u8(vld1q_u8(row + x + 1), vld1q_u8(row + x - 1));
    const uint8x16_t down = vabdq_u8(vld1q_u8(below + x), vld1q_u8(above + x));
    vst1q_u8(out + x, vqaddq_u8(across, down));
  };
  int x = 1;
  for (; x + 17 <= width; x += 16)
    block(x);
  if (x + 1 < width) block(width - 17);  // the last pixels again, overlapping
  out[0] = 0;
  out[width - 1] = 0;
}

void texture_cue_row_scalar(const std::uint8_t* background_edges, const std::uint8_t* edges,
                            int count, std::uint8_t min_drop, std::uint8_t* foreground) {
  for (int i = 0; i < count; ++i)
    if (std::max(0, background_edges[i] - std::min(255, edges[i] + edges[i] / 2)) >= min_drop)
      foreground[i] = 0xFF;
}

void texture_cue_row_neon(const std::uint8_t* background_edges, const std::uint8_t* edges,
                          int count, std::uint8_t min_drop, std::uint8_t* foreground) {
  const uint8x16_t threshold = vdupq_n_u8(min_drop);
  int i = 0;
  for (; i + 16 <= count; i += 16) {
    const uint8x16_t edge = vld1q_u8(edges + i);
    const uint8x16_t drop =
        vqsubq_u8(vld1q_u8(background_edges + i), vqaddq_u8(edge, vshrq_n_u8(edge, 1)));
    vst1q_u8(foreground + i, vorrq_u8(vld1q_u8(foreground + i), vcgeq_u8(drop, threshold)));
  }
  texture_cue_row_scalar(background_edges + i, edges + i, count - i, min_drop, foreground + i);
}

namespace {

using GradientRow = void (*)(const std::uint8_t*, const std::uint8_t*, const std::uint8_t*, int,
                             std::uint8_t*);
using TextureCueRow = void (*)(const std::uint8_t*, const std::uint8_t*, int, std::uint8_t,
                               std::uint8_t*);

void two_sided_texture_cue_row_with(GradientRow gradient, TextureCueRow cue, ThreeRows luma,
                                    ThreeRows background, int count, std::uint8_t min_drop,
                                    std::uint8_t* scratch, std::uint8_t* foreground) {
  if (count <= 0) return;
  const int n = count + 2;  // one column beyond each end
  const auto size = static_cast<std::size_t>(count);
  std::uint8_t* edges = scratch;
  std::uint8_t* background_edges = edges + n;
  std::uint8_t* down = background_edges + n;
  std::uint8_t* up = down + count;
  std::fill_n(down, size, std::uint8_t{0});
  std::fill_n(up, size, std::uint8_t{0});
  gradient(luma.row - 1, luma.row - 1, luma.below - 1, n, edges);
  gradient(background.row - 1, background.row - 1, background.below - 1, n, background_edges);
  cue(background_edges + 1, edges + 1, count, min_drop, down);
  gradient(luma.above - 1, luma.row - 1, luma.row - 1, n, edges);
  gradient(background.above - 1, background.row - 1, background.row - 1, n, background_edges);
  cue(background_edges + 1, edges + 1, count, min_drop, up);
  for (std::size_t i = 0; i < size; ++i)
    foreground[i] |= static_cast<std::uint8_t>(down[i] & up[i]);
}

}  // namespace

void two_sided_texture_cue_row_scalar(ThreeRows luma, ThreeRows background, int count,
                                      std::uint8_t min_drop, std::uint8_t* scratch,
                                      std::uint8_t* foreground) {
  two_sided_texture_cue_row_with(gradient_row_scalar, texture_cue_row_scalar, luma, background,
                                 count, min_drop, scratch, foreground);
}

void two_sided_texture_cue_row_neon(ThreeRows luma, ThreeRows background, int count,
                                    std::uint8_t min_drop, std::uint8_t* scratch,
                                    std::uint8_t* foreground) {
  two_sided_texture_cue_row_with(gradient_row_neon, texture_cue_row_neon, luma, background, count,
                                 min_drop, scratch, foreground);
}

void mean_to_luma_row_scalar(const std::int16_t* mean_q7, int count, std::uint8_t* luma) {
  for (int i = 0; i < count; ++i)
    luma[i] = static_cast<std::uint8_t>(std::clamp((mean_q7[i] + 64) >> 7, 0, 255));
}

void mean_to_luma_row_neon(const std::int16_t* mean_q7, int count, std::uint8_t* luma) {
  int i = 0;
  for (; i + 8 <= count; i += 8)
    vst1_u8(luma + i, vqrshrun_n_s16(vld1q_s16(mean_q7 + i), 7));
  mean_to_luma_row_scalar(mean_q7 + i, count - i, luma + i);
}

}  // namespace stridecam
