// Non-owning views of 2D pixel planes. Owners (workspaces sized in
// configure()) hand these out; algorithms borrow them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace stridecam {

template <typename Pixel>
struct ImageView {
  Pixel* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // in Pixels, >= width

  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
  Pixel* row(int y) const { return data + static_cast<std::ptrdiff_t>(y) * stride; }
  Pixel& at(int x, int y) const { return row(y)[x]; }
  bool same_size(int w, int h) const { return width == w && height == h; }
  operator ImageView<const Pixel>() const {  // NOLINT(google-explicit-constructor)
    return {data, width, height, stride};
  }
};

using GrayView = ImageView<std::uint8_t>;
using ConstGrayView = ImageView<const std::uint8_t>;

}  // namespace stridecam
