// Connected blobs of a bit-packed mask, found on runs (a row's stretches of
// equal pixels, read 64 at a time with count-trailing-zeros) joined by
// union-find. Set pixels connect 8-ways, clear pixels 4-ways (the usual pair,
// so a diagonal gap never both separates and joins). Storage is sized for the
// worst case in configure(); labelling never allocates.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algo/core/status.hpp"
#include "algo/image/bit_mask.hpp"

namespace stridecam {

struct PixelBox {  // [x0, x1) x [y0, y1)
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;

  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  PixelBox grown(int dx, int dy) const { return {x0 - dx, y0 - dy, x1 + dx, y1 + dy}; }
  PixelBox clipped(const PixelBox& limit) const;
  PixelBox united(const PixelBox& other) const;
  bool intersects(const PixelBox& other) const;
};

struct MaskRun {
  std::int32_t y;
  std::int32_t x0;  // [x0, x1)
  std::int32_t x1;
  std::int32_t blob;
};

struct Blob {
  int area_px = 0;
  PixelBox box;
  bool touches_edge = false;  // reaches the border of the labelled box
};

class BlobLabeller {
 public:
  Status configure(int width, int height);

  // Labels blobs of set (`value` true) or clear pixels inside `box`; returns their count.
  int label(const BitMaskView& mask, bool value, const PixelBox& box);
  std::span<const Blob> blobs() const { return {blobs_.data(), blob_count_}; }
  std::span<const MaskRun> runs() const { return {runs_.data(), run_count_}; }
  // Marks blob `index` for paint_selected(); label() clears all marks.
  void select(int index) { selected_[static_cast<std::size_t>(index)] = 1; }
  bool is_selected(int index) const { return selected_[static_cast<std::size_t>(index)] != 0; }
  // Sets every pixel of every selected blob in `mask`.
  void paint_selected(const BitMaskView& mask) const;

 private:
  std::int32_t find_root(std::int32_t i);
  void unite(std::int32_t a, std::int32_t b);

  int width_ = 0;
  int height_ = 0;
  std::vector<MaskRun> runs_;
  std::vector<std::int32_t> parent_;
  std::vector<std::int32_t> blob_of_root_;
  std::vector<Blob> blobs_;
  std::vector<std::uint8_t> selected_;
  std::size_t run_count_ = 0;
  std::size_t blob_count_ = 0;
};

}  // namespace stridecam
