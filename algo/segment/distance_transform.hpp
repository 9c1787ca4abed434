// Chamfer (3-4) distance to the nearest edge pixel, for a registration cost
// that rewards model edges near silhouette edges. Two raster passes; the
// part of each pass that reads the neighbouring row is NEON, the running
// minimum along a row is inherently sequential and scalar.
#pragma once

#include <cstdint>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/segment/blob_labeller.hpp"

namespace stridecam {

inline constexpr std::uint16_t kChamferFar = 0x3FFF;  // "no edge yet"; +4 never overflows

// row[x] = min(row[x], neighbour[x] + 3, neighbour[x - 1] + 4, neighbour[x + 1] + 4)
void chamfer_from_row_scalar(const std::uint16_t* neighbour, std::uint16_t* row, int width);
void chamfer_from_row_neon(const std::uint16_t* neighbour, std::uint16_t* row, int width);

// Edge bytes (nonzero = edge) to initial distances: 0 on edges, kChamferFar elsewhere.
void chamfer_init_row_scalar(const std::uint8_t* edges, std::uint16_t* row, int width);
void chamfer_init_row_neon(const std::uint8_t* edges, std::uint16_t* row, int width);

// Chamfer units (3 per pixel step) to whole pixels, min(255, (d + 1) / 3).
void chamfer_to_pixels_row_scalar(const std::uint16_t* row, int width, std::uint8_t* out);
void chamfer_to_pixels_row_neon(const std::uint16_t* row, int width, std::uint8_t* out);

class DistanceTransform {
 public:
  Status configure(int width, int height);
  // Distances in pixels (saturating at 255) from every pixel inside `box` to
  // the nearest edge inside `box`; pixels outside `box` are 255. Pass the same
  // `distance_px` every call: only the last call's box is reset to 255.
  void run(ConstGrayView edges, const PixelBox& box, GrayView distance_px);

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint16_t> work_;
  PixelBox last_box_;
  bool first_run_ = true;
};

}  // namespace stridecam
