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

// A camera frame in 4:2:0: the luma plane and, when the source has colour,
// its Cb (u) and Cr (v) planes at half size, (width + 1) / 2 x (height + 1) / 2,
// as libcamera's YUV420 and a y4m file's C420 deliver them. Empty chroma
// views mean a luma-only source; a luma view converts to one.
struct ConstYuvView {
  ConstGrayView y;
  ConstGrayView u;
  ConstGrayView v;

  ConstYuvView() = default;
  ConstYuvView(ConstGrayView luma) : y(luma) {}  // NOLINT(google-explicit-constructor)
  ConstYuvView(ConstGrayView luma, ConstGrayView cb, ConstGrayView cr) : y(luma), u(cb), v(cr) {}
  bool has_chroma() const { return !u.empty() && !v.empty(); }
};

}  // namespace stridecam
