#include "drivers/camera/yuv420_layout.hpp"

#include <algorithm>

namespace stridecam {
namespace {

// Bytes a plane of `rows` rows of `row_bytes` each needs at `stride`.
std::size_t plane_bytes(std::size_t stride, std::size_t row_bytes, std::size_t rows) {
  return rows == 0 ? 0 : stride * (rows - 1) + row_bytes;
}

}  // namespace

Yuv420Planes locate_yuv420_planes(std::span<const BufferPlane> planes, int width, int height,
                                  std::size_t luma_stride) {
  Yuv420Planes out;
  if (planes.empty() || width <= 0 || height <= 0) return out;
  out.y = {planes[0].fd, planes[0].offset};
  const auto chroma_width = static_cast<std::size_t>((width + 1) / 2);
  const auto chroma_height = static_cast<std::size_t>((height + 1) / 2);
  out.chroma_stride = luma_stride / 2;
  if (out.chroma_stride < chroma_width) return out;
  const std::size_t chroma_bytes = plane_bytes(out.chroma_stride, chroma_width, chroma_height);
  if (planes.size() >= 3) {
    if (planes[1].length < chroma_bytes || planes[2].length < chroma_bytes) return out;
    out.u = {planes[1].fd, planes[1].offset};
    out.v = {planes[2].fd, planes[2].offset};
  } else {
    // One plane: Y, then Cb, then Cr, each at its stride, with no gap.
    const std::size_t luma_bytes = luma_stride * static_cast<std::size_t>(height);
    const std::size_t cb_bytes = out.chroma_stride * chroma_height;
    if (planes[0].length < luma_bytes + cb_bytes + chroma_bytes) return out;
    out.u = {planes[0].fd, planes[0].offset + luma_bytes};
    out.v = {planes[0].fd, planes[0].offset + luma_bytes + cb_bytes};
  }
  out.has_chroma = true;
  return out;
}

std::size_t mapped_length(std::span<const BufferPlane> planes, int fd) {
  std::size_t length = 0;
  for (const BufferPlane& p : planes) {
    if (p.fd == fd) length = std::max(length, p.offset + p.length);
  }
  return length;
}

}  // namespace stridecam
