#include "algo/segment/luma_downsampler.hpp"

#include <algorithm>
#include <cstring>

#include "algo/core/check.hpp"
#include "algo/core/neon.hpp"

namespace stridecam {

void downsample_half_row_scalar(const std::uint8_t* row0, const std::uint8_t* row1,
                                std::uint8_t* out, int out_width) {
  for (int x = 0; x < out_width; ++x) {
    const int sum = row0[2 * x] + row0[2 * x + 1] + row1[2 * x] + row1[2 * x + 1];
    out[x] = static_cast<std::uint8_t>((sum + 2) >> 2);
  }
}

void downsample_half_row_neon(const std::uint8_t* row0, const std::uint8_t* row1, std::uint8_t* out,
                              int out_width) {
  int x = 0;
  for (; x + 16 <= out_width; x += 16) {
    const uint16x8_t top_lo = vpaddlq_u8(vld1q_u8(row0 + 2 * x));
    const uint16x8_t top_hi = vpaddlq_u8(vld1q_u8(row0 + 2 * x + 16));
    const uint16x8_t sum_lo = vpadalq_u8(top_lo, vld1q_u8(row1 + 2 * x));
    const uint16x8_t sum_hi = vpadalq_u8(top_hi, vld1q_u8(row1 + 2 * x + 16));
    vst1q_u8(out + x, vcombine_u8(vrshrn_n_u16(sum_lo, 2), vrshrn_n_u16(sum_hi, 2)));
  }
  if (x < out_width) downsample_half_row_scalar(row0 + 2 * x, row1 + 2 * x, out + x, out_width - x);
}

namespace {
inline std::uint8_t average3(int a, int b, int c) {  // (a + 2b + c) / 4 as two rounded halvings
  return static_cast<std::uint8_t>((((a + c + 1) >> 1) + b + 1) >> 1);
}
}  // namespace

void smooth_row_scalar(const std::uint8_t* above, const std::uint8_t* row,
                       const std::uint8_t* below, int width, std::uint8_t* vertical,
                       std::uint8_t* out) {
  for (int x = 0; x < width; ++x)
    vertical[x] = average3(above[x], row[x], below[x]);
  for (int x = 1; x + 1 < width; ++x)
    out[x] = average3(vertical[x - 1], vertical[x], vertical[x + 1]);
  out[0] = vertical[0];
  if (width > 1) out[width - 1] = vertical[width - 1];
}

void smooth_row_neon(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below,
                     int width, std::uint8_t* vertical, std::uint8_t* out) {
  // vrhaddq_u8 is one SSE pavgb on hosts: 16 pixels per operation.
  int x = 0;
  for (; x + 16 <= width; x += 16) {
    const uint8x16_t outer = vrhaddq_u8(vld1q_u8(above + x), vld1q_u8(below + x));
    vst1q_u8(vertical + x, vrhaddq_u8(outer, vld1q_u8(row + x)));
  }
  for (; x < width; ++x)
    vertical[x] = average3(above[x], row[x], below[x]);
  x = 1;
  for (; x + 17 <= width; x += 16) {
    const uint8x16_t outer = vrhaddq_u8(vld1q_u8(vertical + x - 1), vld1q_u8(vertical + x + 1));
    vst1q_u8(out + x, vrhaddq_u8(outer, vld1q_u8(vertical + x)));
  }
  for (; x + 1 < width; ++x)
    out[x] = average3(vertical[x - 1], vertical[x], vertical[x + 1]);
  out[0] = vertical[0];
  if (width > 1) out[width - 1] = vertical[width - 1];
}

void processing_size_for(int input_width, int input_height, int wanted_width, int wanted_height,
                         int& width, int& height) {
  width = std::min(wanted_width, input_width);
  if (wanted_height > 0) {
    height = std::min(wanted_height, input_height);
    return;
  }
  // Same aspect, rounded to an even height (YUV420 rows come in pairs).
  const long long num = static_cast<long long>(width) * input_height;
  height = static_cast<int>((num + input_width) / (2LL * input_width)) * 2;
  height = std::clamp(height, 1, input_height);
}

Status LumaDownsampler::configure(int input_width, int input_height, int output_width,
                                  int output_height, bool allow_upsampling) {
  if (output_width <= 0 || output_height <= 0 ||
      (!allow_upsampling && (output_width > input_width || output_height > input_height))) {
    return Status::error(StatusCode::kInvalidArgument,
                         "cannot reduce %dx%d luma to %dx%d (only downsampling)", input_width,
                         input_height, output_width, output_height);
  }
  in_width_ = input_width;
  in_height_ = input_height;
  out_width_ = output_width;
  out_height_ = output_height;
  if (input_width == output_width && input_height == output_height) {
    mode_ = Mode::kCopy;
  } else if (input_width == 2 * output_width && input_height == 2 * output_height) {
    mode_ = Mode::kHalf;
  } else {
    mode_ = Mode::kArea;
  }
  x_begin_.resize(static_cast<std::size_t>(output_width) + 1);
  y_begin_.resize(static_cast<std::size_t>(output_height) + 1);
  for (int x = 0; x <= output_width; ++x)
    x_begin_[static_cast<std::size_t>(x)] =
        static_cast<int>(static_cast<long long>(x) * input_width / output_width);
  for (int y = 0; y <= output_height; ++y)
    y_begin_[static_cast<std::size_t>(y)] =
        static_cast<int>(static_cast<long long>(y) * input_height / output_height);
  column_sums_.assign(static_cast<std::size_t>(input_width), 0);
  return Status::ok();
}

void LumaDownsampler::run(ConstGrayView in, GrayView out) {
  STRIDECAM_CHECK(in.same_size(in_width_, in_height_) && out.same_size(out_width_, out_height_));
  switch (mode_) {
    case Mode::kCopy:
      for (int y = 0; y < out_height_; ++y)
        std::memcpy(out.row(y), in.row(y), static_cast<std::size_t>(out_width_));
      return;
    case Mode::kHalf:
      for (int y = 0; y < out_height_; ++y)
        downsample_half_row_neon(in.row(2 * y), in.row(2 * y + 1), out.row(y), out_width_);
      return;
    case Mode::kArea:
      break;
  }
  for (int y = 0; y < out_height_; ++y) {
    const int y0 = y_begin_[static_cast<std::size_t>(y)];
    const int y1 = std::max(y0 + 1, y_begin_[static_cast<std::size_t>(y) + 1]);
    std::fill(column_sums_.begin(), column_sums_.end(), 0U);
    for (int sy = y0; sy < y1; ++sy) {
      const std::uint8_t* src = in.row(sy);
      for (int sx = 0; sx < in_width_; ++sx)
        column_sums_[static_cast<std::size_t>(sx)] += src[sx];
    }
    std::uint8_t* dst = out.row(y);
    for (int x = 0; x < out_width_; ++x) {
      const int x0 = x_begin_[static_cast<std::size_t>(x)];
      const int x1 = std::max(x0 + 1, x_begin_[static_cast<std::size_t>(x) + 1]);
      std::uint32_t sum = 0;
      for (int sx = x0; sx < x1; ++sx)
        sum += column_sums_[static_cast<std::size_t>(sx)];
      const auto n = static_cast<std::uint32_t>((x1 - x0) * (y1 - y0));
      dst[x] = static_cast<std::uint8_t>((sum + n / 2) / n);
    }
  }
}

}  // namespace stridecam
