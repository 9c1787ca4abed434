#include "tests/bench/clip_frames.hpp"

#include <opencv2/imgproc.hpp>

#include "drivers/camera/open_video.hpp"
#include "drivers/camera/y4m_file_source.hpp"
#include "tests/synth/clip_renderer.hpp"
#include "tests/synth/loop.hpp"
#include "tests/synth/motion.hpp"

namespace stridecam::bench {
namespace {

class RenderedClip final : public ClipFrames {
 public:
  Status open(const synth::ClipOptions& o) {
    options_ = o;
    STRIDECAM_RETURN_IF_ERROR(synth::validate_options(o));
    const std::filesystem::path src =
        o.motion.empty() ? (o.data_dir.empty() ? synth::default_data_dir() : o.data_dir) : o.motion;
    STRIDECAM_RETURN_IF_ERROR(synth::load_motion(src, &motion_));
    STRIDECAM_RETURN_IF_ERROR(synth::prepare_motion(&motion_));
    STRIDECAM_RETURN_IF_ERROR(loop_.configure(&motion_));
    return renderer_.configure(o, &motion_, &loop_);
  }
  int width() const override { return options_.width; }
  int height() const override { return options_.height; }
  double fps() const override { return options_.fps; }
  int frame_count() const override { return renderer_.frame_count(); }
  Status next(ClipFrame& frame) override {
    if (index_ >= renderer_.frame_count()) {
      return Status::error(StatusCode::kEndOfStream, "end of clip");
    }
    try {
      synth::FrameTruth truth;
      renderer_.render(index_++, &truth);
      // The same conversion the generator's y4m writer uses: I420, Y plane first.
      cv::cvtColor(renderer_.frame(), yuv_, cv::COLOR_BGR2YUV_I420);
      mask_ = renderer_.mask();
      shadow_ = renderer_.shadow_mask();
    } catch (const cv::Exception& e) {
      return Status::error(StatusCode::kInternal, "rendering failed: %s", e.what());
    }
    frame.luma = {yuv_.ptr<std::uint8_t>(0), width(), height(), width()};
    const int cw = width() / 2, ch = height() / 2;  // the generator's sizes are even
    const std::uint8_t* chroma = yuv_.ptr<std::uint8_t>(0) + std::ptrdiff_t{width()} * height();
    frame.u = {chroma, cw, ch, cw};
    frame.v = {chroma + std::ptrdiff_t{cw} * ch, cw, ch, cw};
    frame.truth = {mask_.ptr<std::uint8_t>(0), width(), height(),
                   static_cast<std::ptrdiff_t>(mask_.step[0])};
    frame.shadow = {};
    if (!shadow_.empty())
      frame.shadow = {shadow_.ptr<std::uint8_t>(0), width(), height(),
                      static_cast<std::ptrdiff_t>(shadow_.step[0])};
    return Status::ok();
  }

 private:
  synth::ClipOptions options_;
  synth::Motion motion_;
  synth::MotionLoop loop_;
  synth::ClipRenderer renderer_;
  cv::Mat yuv_, mask_, shadow_;
  int index_ = 0;
};

class SourcePair final : public ClipFrames {
 public:
  SourcePair(std::unique_ptr<FrameSource> video, std::unique_ptr<FrameSource> masks,
             std::unique_ptr<FrameSource> shadows = nullptr)
      : video_(std::move(video)), masks_(std::move(masks)), shadows_(std::move(shadows)) {}
  int width() const override { return video_->info().width; }
  int height() const override { return video_->info().height; }
  double fps() const override { return video_->info().fps; }
  int frame_count() const override { return static_cast<int>(video_->info().frame_count); }
  Status next(ClipFrame& frame) override {
    Frame f;
    STRIDECAM_RETURN_IF_ERROR(video_->next(f));
    frame.luma = f.luma;
    frame.u = f.u;
    frame.v = f.v;
    frame.truth = {};
    if (masks_) {
      Frame m;
      STRIDECAM_RETURN_IF_ERROR(masks_->next(m));
      frame.truth = m.luma;
    }
    frame.shadow = {};
    if (shadows_) {
      Frame m;
      STRIDECAM_RETURN_IF_ERROR(shadows_->next(m));
      frame.shadow = m.luma;
    }
    return Status::ok();
  }

 private:
  std::unique_ptr<FrameSource> video_, masks_, shadows_;
};

}  // namespace

Result<std::unique_ptr<ClipFrames>> render_clip(const synth::ClipOptions& options) {
  auto clip = std::make_unique<RenderedClip>();
  STRIDECAM_RETURN_IF_ERROR(clip->open(options));
  return std::unique_ptr<ClipFrames>(std::move(clip));
}

Result<std::unique_ptr<ClipFrames>> open_clip_directory(const std::filesystem::path& dir) {
  auto video = Y4mFileSource::open((dir / "video.y4m").string());
  if (!video) return video.status();
  auto masks = Y4mFileSource::open((dir / "masks.y4m").string());
  if (!masks) return masks.status();
  std::unique_ptr<FrameSource> shadows;
  if (std::filesystem::exists(dir / "shadows.y4m")) {
    auto opened = Y4mFileSource::open((dir / "shadows.y4m").string());
    if (!opened) return opened.status();
    shadows = std::move(opened.value());
  }
  return std::unique_ptr<ClipFrames>(std::make_unique<SourcePair>(
      std::move(video.value()), std::move(masks.value()), std::move(shadows)));
}

Result<std::unique_ptr<ClipFrames>> open_plain_video(const std::string& path) {
  auto video = open_video(path, 0.0);
  if (!video) return video.status();
  return std::unique_ptr<ClipFrames>(
      std::make_unique<SourcePair>(std::move(video.value()), nullptr));
}

}  // namespace stridecam::bench
