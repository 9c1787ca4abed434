// stridecam-bench-segmentation-cg: instruction counts for callgrind. Frames
// come from a y4m clip and are all read before the measured region;
// callgrind counts only between the client requests (run it with
// --instr-atstart=no; see callgrind_segmentation.sh). No OpenCV videoio here.
#include <valgrind/callgrind.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "drivers/camera/y4m_file_source.hpp"
#include "tests/bench/side_by_side.hpp"

namespace stridecam::bench {
namespace {

constexpr const char* kUsage =
    "usage: stridecam-bench-segmentation-cg ours|mog2 VIDEO.y4m [--frames N]\n"
    "  learns on the first 1.5 s, warms up to 2 s (the runner's entrance in the\n"
    "  generator's clips), then measures N frames (default 120)\n";

int measure(const std::string& path, bool mog2, int frames) {
  auto opened = Y4mFileSource::open(path);
  if (!opened) {
    std::fprintf(stderr, "stridecam-bench-segmentation-cg: %.*s\n",
                 static_cast<int>(opened.status().message().size()),
                 opened.status().message().data());
    return 1;
  }
  Y4mFileSource& reader = *opened.value();
  const VideoInfo& info = reader.info();
  SegmenterConfig config;
  config.frame_rate_hz = static_cast<float>(info.fps);
  config.learning_s = 1.5F;
  SideBySide both;
  if (!both.configure(config, info.width, info.height).is_ok()) return 1;
  Segmenter& seg = both.segmenter();
  const int w = seg.processing_width(), h = seg.processing_height();
  const int in_w = info.width, in_h = info.height;
  const int warmup = static_cast<int>(2.0 * info.fps);
  const int cw = (in_w + 1) / 2, ch = (in_h + 1) / 2;
  // MOG2 gets what ours works on: the reduced luma and chroma, as one
  // 3-channel image made before the measured region.
  LumaDownsampler downsampler, chroma_downsampler;
  if (!downsampler.configure(in_w, in_h, w, h).is_ok() ||
      !chroma_downsampler.configure(cw, ch, w, h, true).is_ok())
    return 1;
  std::vector<std::vector<std::uint8_t>> input;
  std::vector<cv::Mat> small;
  bool colour = true;
  for (int i = 0; i < warmup + frames; ++i) {
    Frame frame;
    if (!reader.next(frame).is_ok()) break;
    colour = colour && !frame.u.empty();
    const std::size_t luma_bytes = static_cast<std::size_t>(in_w) * in_h;
    const std::size_t chroma_bytes = static_cast<std::size_t>(cw) * ch;
    auto& in = input.emplace_back(luma_bytes + 2 * chroma_bytes);
    std::copy_n(frame.luma.data, luma_bytes, in.data());
    if (colour) {
      std::copy_n(frame.u.data, chroma_bytes, in.data() + luma_bytes);
      std::copy_n(frame.v.data, chroma_bytes, in.data() + luma_bytes + chroma_bytes);
    }
    cv::Mat planes[3] = {cv::Mat(h, w, CV_8UC1), cv::Mat(h, w, CV_8UC1), cv::Mat(h, w, CV_8UC1)};
    downsampler.run({in.data(), in_w, in_h, in_w}, {planes[0].ptr<std::uint8_t>(), w, h, w});
    if (colour) {
      chroma_downsampler.run({in.data() + luma_bytes, cw, ch, cw},
                             {planes[1].ptr<std::uint8_t>(), w, h, w});
      chroma_downsampler.run({in.data() + luma_bytes + chroma_bytes, cw, ch, cw},
                             {planes[2].ptr<std::uint8_t>(), w, h, w});
      cv::merge(planes, 3, small.emplace_back());
    } else {
      small.push_back(planes[0]);
    }
  }
  const int total = static_cast<int>(input.size());
  if (total <= warmup) {
    std::fprintf(stderr, "stridecam-bench-segmentation-cg: '%s' has only %d frames\n", path.c_str(),
                 total);
    return 1;
  }
  const std::size_t luma_bytes = static_cast<std::size_t>(in_w) * in_h;
  const std::size_t chroma_bytes = static_cast<std::size_t>(cw) * ch;
  for (int i = 0; i < total; ++i) {
    if (i == warmup) CALLGRIND_START_INSTRUMENTATION;
    const auto k = static_cast<std::size_t>(i);
    const std::uint8_t* p = input[k].data();
    const ConstGrayView luma{p, in_w, in_h, in_w};
    const ConstYuvView yuv = colour ? ConstYuvView(luma, {p + luma_bytes, cw, ch, cw},
                                                   {p + luma_bytes + chroma_bytes, cw, ch, cw})
                                    : ConstYuvView(luma);
    if (mog2) {
      both.apply_mog2(small[k]);
    } else if (!seg.process(yuv).is_ok()) {
      std::fprintf(stderr, "stridecam-bench-segmentation-cg: frame %d failed\n", i);
      return 1;
    }
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("callgrind_frames=%d size=%dx%d who=%s input=%s\n", total - warmup, w, h,
              mog2 ? "mog2" : "ours", colour ? "yuv" : "luma");
  return 0;
}

}  // namespace
}  // namespace stridecam::bench

int main(int argc, char** argv) {
  if (argc < 3 || (std::strcmp(argv[1], "ours") != 0 && std::strcmp(argv[1], "mog2") != 0)) {
    std::fputs(stridecam::bench::kUsage, stderr);
    return 2;
  }
  int frames = 120;
  if (argc == 5 && std::strcmp(argv[3], "--frames") == 0) frames = std::atoi(argv[4]);
  cv::setNumThreads(1);
  return stridecam::bench::measure(argv[2], std::strcmp(argv[1], "mog2") == 0, frames);
}
