// Morphology on bit-packed masks: one 64-bit operation handles 64 pixels, so
// a 3x3 dilation or erosion of a 320x240 mask costs a few thousand
// instructions. Pixels outside the image count as clear.
#pragma once

#include "algo/image/bit_mask.hpp"

namespace stridecam {

// In place, by a (2r+1)-pixel square: r horizontal then r vertical passes.
// `scratch` (same size as mask, at least 2 rows) holds rows a pass still needs.
void dilate_square(const BitMaskView& mask, const BitMaskView& scratch, int radius_px);
void erode_square(const BitMaskView& mask, const BitMaskView& scratch, int radius_px);

// dst = the pixels with at least `min_count` set pixels among the nine of
// their 3x3 neighbourhood in src (5 = majority). src and dst differ.
void count_filter_3x3(const BitMaskView& src, const BitMaskView& dst, int min_count);

// Copies src into dst (same size).
void copy_bits(const BitMaskView& src, const BitMaskView& dst);

}  // namespace stridecam
