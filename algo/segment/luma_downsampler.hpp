// Reduces the camera's luma plane to the processing size: a NEON 2x2 box
// average when the input is exactly twice the output (the device's
// low-resolution stream), a generic area average otherwise, a copy at 1:1.
#pragma once

#include <cstdint>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"

namespace stridecam {

// One output row of a 2x2 box average: out[x] = round(mean of the 2x2 block).
void downsample_half_row_scalar(const std::uint8_t* row0, const std::uint8_t* row1,
                                std::uint8_t* out, int out_width);
void downsample_half_row_neon(const std::uint8_t* row0, const std::uint8_t* row1, std::uint8_t* out,
                              int out_width);

// A [1 2 1] x [1 2 1] / 16 smoothing of one row from rows y-1, y, y+1, each
// 1-D pass as two rounded halvings ((a + c) / 2 + b) / 2 (noise sigma x about
// 0.4, so faint differences over an area stand out); the first and last
// columns are smoothed vertically only. `vertical` is a scratch row of `width`.
void smooth_row_scalar(const std::uint8_t* above, const std::uint8_t* row,
                       const std::uint8_t* below, int width, std::uint8_t* vertical,
                       std::uint8_t* out);
void smooth_row_neon(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below,
                     int width, std::uint8_t* vertical, std::uint8_t* out);

// The processing size for an input, keeping its aspect ratio when height is 0.
// Never upsamples: a smaller input is processed at its own size.
void processing_size_for(int input_width, int input_height, int wanted_width, int wanted_height,
                         int& width, int& height);

class LumaDownsampler {
 public:
  // `allow_upsampling`: an axis may grow (each output pixel then takes the
  // nearest input pixel): chroma of an input narrower than twice the
  // processing width.
  Status configure(int input_width, int input_height, int output_width, int output_height,
                   bool allow_upsampling = false);
  // `in` and `out` must have the configured sizes (the caller checks).
  void run(ConstGrayView in, GrayView out);

 private:
  enum class Mode { kCopy, kHalf, kArea };
  Mode mode_ = Mode::kCopy;
  int in_width_ = 0, in_height_ = 0, out_width_ = 0, out_height_ = 0;
  std::vector<int> x_begin_, y_begin_;  // source ranges: [begin[i], begin[i + 1])
  std::vector<std::uint32_t> column_sums_;
};

}  // namespace stridecam
