// Where a YUV420 frame buffer keeps its Y, Cb and Cr planes. libcamera 0.0.3
// describes a buffer as planes (a dmabuf fd, an offset and a length each):
// three planes, on one fd at increasing offsets or on separate fds, or a
// single plane holding all three one after another. Kept free of libcamera
// types so it is tested on a machine without a camera.
#pragma once

#include <cstddef>
#include <span>

namespace stridecam {

struct BufferPlane {
  int fd = -1;
  std::size_t offset = 0;  // within the fd's memory
  std::size_t length = 0;
};

struct Yuv420Planes {
  struct Place {
    int fd = -1;
    std::size_t offset = 0;  // where the plane starts within the fd's memory
  };
  Place y, u, v;
  std::size_t chroma_stride = 0;  // bytes per Cb/Cr row: half the Y stride
  bool has_chroma = false;        // false: the buffer is too small for them (luma only)
};

// `luma_stride` in bytes; the chroma planes are (width + 1) / 2 x (height + 1) / 2.
Yuv420Planes locate_yuv420_planes(std::span<const BufferPlane> planes, int width, int height,
                                  std::size_t luma_stride);

// How many bytes of `fd` must be mapped to reach every plane on it.
std::size_t mapped_length(std::span<const BufferPlane> planes, int fd);

}  // namespace stridecam
