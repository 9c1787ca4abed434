#include "tests/bench/side_by_side.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "tests/support/allocation_guard.hpp"

namespace stridecam::bench {
namespace {

double elapsed_ns(std::chrono::steady_clock::time_point from) {
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - from).count();
}

cv::Mat wrap(ConstGrayView v) {
  return cv::Mat(v.height, v.width, CV_8UC1, const_cast<std::uint8_t*>(v.data),
                 static_cast<std::size_t>(v.stride));
}

double fraction_on(ConstGrayView v, std::uint8_t on_value) {
  std::uint64_t on = 0;
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x)
      on += on_value ? v.row(y)[x] == on_value : v.row(y)[x] != 0;
  return static_cast<double>(on) / (static_cast<double>(v.width) * v.height);
}

void write_plane(std::FILE* f, ConstGrayView v) {
  for (int y = 0; y < v.height; ++y)
    std::fwrite(v.row(y), 1, static_cast<std::size_t>(v.width), f);
}

void write_pgm(const char* path, ConstGrayView v) {
  std::FILE* f = std::fopen(path, "wb");
  if (!f) return;
  std::fprintf(f, "P5\n%d %d\n255\n", v.width, v.height);
  write_plane(f, v);
  std::fclose(f);
}

}  // namespace

Status SideBySide::configure(const SegmenterConfig& config, int width, int height) {
  STRIDECAM_RETURN_IF_ERROR(segmenter_.configure(config, width, height));
  width_ = segmenter_.processing_width();
  height_ = segmenter_.processing_height();
  STRIDECAM_RETURN_IF_ERROR(truth_downsampler_.configure(width, height, width_, height_));
  small_truth_.assign(static_cast<std::size_t>(width_) * height_, 0);
  small_shadow_.assign(static_cast<std::size_t>(width_) * height_, 0);
  mog2_ = cv::createBackgroundSubtractorMOG2();
  return Status::ok();
}

void SideBySide::feed_mog2(ConstGrayView luma, ConstGrayView u, ConstGrayView v) {
  if (u.empty() || v.empty()) {
    mog2_->apply(wrap(luma), mog2_foreground_);
    return;
  }
  const cv::Mat planes[] = {wrap(luma), wrap(u), wrap(v)};
  cv::merge(planes, 3, mog2_input_);
  mog2_->apply(mog2_input_, mog2_foreground_);
}

Result<StepResult> SideBySide::step(ConstYuvView luma, ConstGrayView truth, ConstGrayView shadow,
                                    MaskScores* ours, MaskScores* mog2) {
  StepResult step;
  step.scored = segmenter_.phase() == SegmentationPhase::kTracking;
  const auto start = std::chrono::steady_clock::now();
  Result<SegmentationFrame> frame = [&] {
    testing::AllocationGuard guard;
    auto r = segmenter_.process(luma);
    step.allocations = guard.allocations();
    return r;
  }();
  step.ours_ns = elapsed_ns(start);
  if (!frame) return frame.status();
  // STRIDECAM_BENCH_DUMP=N writes frame N's maps as PGM into the current directory.
  if (const char* dump = std::getenv("STRIDECAM_BENCH_DUMP");
      dump && std::atoll(dump) == frame->frame_index) {
    write_pgm("dump_luma.pgm", frame->luma);
    write_pgm("dump_raw.pgm", frame->raw_foreground);
    write_pgm("dump_silhouette.pgm", frame->silhouette);
  }
  const auto mog2_start = std::chrono::steady_clock::now();
  feed_mog2(frame->luma, frame->chroma_u, frame->chroma_v);
  step.mog2_ns = elapsed_ns(mog2_start);
  if (!step.scored) return step;
  const ConstGrayView mog2_mask{mog2_foreground_.ptr<std::uint8_t>(0), width_, height_,
                                static_cast<std::ptrdiff_t>(mog2_foreground_.step[0])};
  step.ours_foreground_fraction = fraction_on(frame->silhouette, 0);
  step.mog2_foreground_fraction = fraction_on(mog2_mask, kMog2Foreground);
  if (truth.empty()) return step;
  // Truth at the processing size: area average, then at least half covered.
  const GrayView small{small_truth_.data(), width_, height_, width_};
  truth_downsampler_.run(truth, small);
  for (auto& t : small_truth_)
    t = t >= 128 ? 255 : 0;
  if (const char* dump = std::getenv("STRIDECAM_BENCH_DUMP");
      dump && std::atoll(dump) == frame->frame_index) {
    write_pgm("dump_truth.pgm", small);
  }
  if (ours) ours->add(frame->silhouette, small);
  if (mog2) mog2->add(mog2_mask, small, kMog2Foreground);
  if (!shadow.empty()) {
    const GrayView small_shadow{small_shadow_.data(), width_, height_, width_};
    truth_downsampler_.run(shadow, small_shadow);
    for (auto& s : small_shadow_)
      s = s >= 128 ? 255 : 0;
    if (ours) ours->add_shadow(frame->silhouette, small_shadow, small);
    if (mog2) mog2->add_shadow(mog2_mask, small_shadow, small, kMog2Foreground);
  }
  // STRIDECAM_BENCH_MASKS=FILE appends every scored frame's luma, silhouette,
  // truth and shadow truth (4 planes at the processing size) for offline study.
  if (const char* masks = std::getenv("STRIDECAM_BENCH_MASKS")) {
    if (!masks_file_) masks_file_ = std::fopen(masks, "wb");
    if (masks_file_) {
      write_plane(masks_file_, frame->luma);
      write_plane(masks_file_, frame->silhouette);
      write_plane(masks_file_, small);
      write_plane(masks_file_, {small_shadow_.data(), width_, height_, width_});
    }
  }
  return step;
}

}  // namespace stridecam::bench
