#include "algo/segment/distance_transform.hpp"

#include <algorithm>
#include <cstring>

#include "algo/core/check.hpp"
#include "algo/core/neon.hpp"

namespace stridecam {
namespace {

inline std::uint16_t plus(std::uint16_t d, std::uint16_t step) {
  return static_cast<std::uint16_t>(std::min<int>(0xFFFF, d + step));
}

}  // namespace

void chamfer_from_row_scalar(const std::uint16_t* nb, std::uint16_t* row, int width) {
  for (int x = 0; x < width; ++x) {
    std::uint16_t d = std::min(row[x], plus(nb[x], 3));
    if (x > 0) d = std::min(d, plus(nb[x - 1], 4));
    if (x + 1 < width) d = std::min(d, plus(nb[x + 1], 4));
    row[x] = d;
  }
}

void chamfer_from_row_neon(const std::uint16_t* nb, std::uint16_t* row, int width) {
  if (width < 10) {
    chamfer_from_row_scalar(nb, row, width);
    return;
  }
  const uint16x8_t three = vdupq_n_u16(3), four = vdupq_n_u16(4);
  // Column 0 reads no left neighbour: do it scalar, then vectors over [1, width - 1).
  const std::uint16_t first = std::min({row[0], plus(nb[0], 3), plus(nb[1], 4)});
  int x = 1;
  for (; x + 9 <= width; x += 8) {
    uint16x8_t d = vminq_u16(vld1q_u16(row + x), vqaddq_u16(vld1q_u16(nb + x), three));
    d = vminq_u16(d, vqaddq_u16(vld1q_u16(nb + x - 1), four));
    d = vminq_u16(d, vqaddq_u16(vld1q_u16(nb + x + 1), four));
    vst1q_u16(row + x, d);
  }
  for (; x < width; ++x) {
    std::uint16_t d = std::min({row[x], plus(nb[x], 3), plus(nb[x - 1], 4)});
    if (x + 1 < width) d = std::min(d, plus(nb[x + 1], 4));
    row[x] = d;
  }
  row[0] = first;
}

void chamfer_init_row_scalar(const std::uint8_t* edges, std::uint16_t* row, int width) {
  for (int x = 0; x < width; ++x)
    row[x] = edges[x] ? 0 : kChamferFar;
}

void chamfer_init_row_neon(const std::uint8_t* edges, std::uint16_t* row, int width) {
  const uint16x8_t far = vdupq_n_u16(kChamferFar);
  int x = 0;
  for (; x + 8 <= width; x += 8) {
    const uint16x8_t e = vmovl_u8(vld1_u8(edges + x));
    vst1q_u16(row + x, vbicq_u16(far, vtstq_u16(e, e)));
  }
  chamfer_init_row_scalar(edges + x, row + x, width - x);
}

void chamfer_to_pixels_row_scalar(const std::uint16_t* row, int width, std::uint8_t* out) {
  for (int x = 0; x < width; ++x) {
    out[x] = static_cast<std::uint8_t>(std::min<int>(255, (std::min<int>(row[x], 765) + 1) / 3));
  }
}

void chamfer_to_pixels_row_neon(const std::uint16_t* row, int width, std::uint8_t* out) {
  // (d + 1) / 3 as a multiply by 21846 / 65536, exact for d + 1 <= 766.
  const uint16x8_t cap = vdupq_n_u16(765), one = vdupq_n_u16(1);
  const uint16x4_t third = vdup_n_u16(21846);
  int x = 0;
  for (; x + 8 <= width; x += 8) {
    const uint16x8_t d = vaddq_u16(vminq_u16(vld1q_u16(row + x), cap), one);
    const uint16x8_t q = vcombine_u16(vshrn_n_u32(vmull_u16(vget_low_u16(d), third), 16),
                                      vshrn_n_u32(vmull_u16(vget_high_u16(d), third), 16));
    vst1_u8(out + x, vqmovn_u16(q));
  }
  chamfer_to_pixels_row_scalar(row + x, width - x, out + x);
}

Status DistanceTransform::configure(int width, int height) {
  if (width <= 0 || height <= 0) {
    return Status::error(StatusCode::kInvalidArgument, "distance transform size %dx%d is empty",
                         width, height);
  }
  width_ = width;
  height_ = height;
  work_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), kChamferFar);
  first_run_ = true;
  last_box_ = {};
  return Status::ok();
}

void DistanceTransform::run(ConstGrayView edges, const PixelBox& requested, GrayView out) {
  STRIDECAM_CHECK(edges.same_size(width_, height_) && out.same_size(width_, height_));
  const PixelBox box = requested.clipped({0, 0, width_, height_});
  // Only what the last call wrote can differ from "far" outside the new box.
  const PixelBox dirty = first_run_ ? PixelBox{0, 0, width_, height_} : last_box_;
  for (int y = dirty.y0; y < dirty.y1; ++y) {
    std::memset(out.row(y) + dirty.x0, 255, static_cast<std::size_t>(dirty.width()));
  }
  first_run_ = false;
  last_box_ = box;
  if (box.empty()) return;
  const int w = box.width();
  auto work_row = [&](int y) { return work_.data() + static_cast<std::ptrdiff_t>(y) * width_; };
  // Values stay <= kChamferFar, so "+ 3" never needs saturation here.
  for (int y = box.y0; y < box.y1; ++y) {
    std::uint16_t* row = work_row(y);
    chamfer_init_row_neon(edges.row(y) + box.x0, row, w);
    if (y > box.y0) chamfer_from_row_neon(work_row(y - 1), row, w);
    std::uint16_t run = row[0];
    for (int x = 1; x < w; ++x) {
      run = std::min<std::uint16_t>(row[x], static_cast<std::uint16_t>(run + 3));
      row[x] = run;
    }
  }
  for (int y = box.y1 - 1; y >= box.y0; --y) {
    std::uint16_t* row = work_row(y);
    if (y + 1 < box.y1) chamfer_from_row_neon(work_row(y + 1), row, w);
    std::uint16_t run = row[w - 1];
    for (int x = w - 2; x >= 0; --x) {
      run = std::min<std::uint16_t>(row[x], static_cast<std::uint16_t>(run + 3));
      row[x] = run;
    }
    chamfer_to_pixels_row_neon(row, w, out.row(y) + box.x0);
  }
}

}  // namespace stridecam
