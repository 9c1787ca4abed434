// Fuzz target: the YUV4MPEG2 reader (`analyze` / `replay` of a .y4m), fed
// from memory through fmemopen. Invariants: no crash; a frame it returns has
// the header's size and its pixels lie inside the reader's buffer.
#include <cstdint>
#include <cstdio>

#include "drivers/camera/y4m_file_source.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using stridecam::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;  // fmemopen needs at least one byte
  std::FILE* file = fmemopen(const_cast<std::uint8_t*>(data), size, "rb");
  if (file == nullptr) return 0;
  auto source = stridecam::Y4mFileSource::open_stream(file, "fuzz.y4m");
  if (!source) return 0;
  const stridecam::VideoInfo& info = source.value()->info();
  require(info.width > 0 && info.height > 0 && info.fps > 0);
  stridecam::Frame frame;
  for (int i = 0; i < 4 && source.value()->next(frame).is_ok(); ++i) {
    require(frame.luma.width == info.width && frame.luma.height == info.height);
    std::uint32_t sum = 0;  // read whole rows, first to last: ASan checks the buffer
    for (int y = 0; y < frame.luma.height; y += 1 + frame.luma.height / 8)
      for (int x = 0; x < frame.luma.width; ++x)
        sum += frame.luma.row(y)[x];
    for (int x = 0; x < frame.luma.width; ++x)
      sum += frame.luma.row(frame.luma.height - 1)[x];
    require(sum <= 255U * 16U * 8192U);
  }
  return 0;
}
