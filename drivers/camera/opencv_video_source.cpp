#include "drivers/camera/opencv_video_source.hpp"

#include <cmath>

#include <cstdlib>
#include <opencv2/imgproc.hpp>

namespace stridecam {
namespace {
// Containers often round their duration: a file counts as truncated only when
// it ends clearly before the frame count it declares.
bool ends_early(std::uint64_t read, std::int64_t declared) {
  return declared > 0 && static_cast<double>(read) < 0.97 * static_cast<double>(declared) - 1.0;
}
}  // namespace

Result<std::unique_ptr<OpenCvVideoSource>> OpenCvVideoSource::open(const std::string& path,
                                                                   double fps_override) {
  std::unique_ptr<OpenCvVideoSource> source(new OpenCvVideoSource());
  source->path_ = path;
  // FFmpeg's own log lines would bury the one clear sentence the user gets.
  // OpenCV reads this once, when it first loads FFmpeg; -8 is AV_LOG_QUIET.
  // A user who sets it (to debug a file) keeps their value.
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);
  try {
    if (!source->capture_.open(path, cv::CAP_FFMPEG) || !source->capture_.isOpened()) {
      return Status::error(StatusCode::kDataLoss,
                           "'%s' cannot be read as a video (not a video, or truncated)",
                           path.c_str());
    }
    VideoInfo& info = source->info_;
    info.width = static_cast<int>(source->capture_.get(cv::CAP_PROP_FRAME_WIDTH));
    info.height = static_cast<int>(source->capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
    info.fps = fps_override > 0 ? fps_override : source->capture_.get(cv::CAP_PROP_FPS);
    const double count = source->capture_.get(cv::CAP_PROP_FRAME_COUNT);
    info.frame_count = count > 0 ? static_cast<std::int64_t>(std::llround(count)) : -1;
    if (info.width <= 0 || info.height <= 0) {
      return Status::error(StatusCode::kDataLoss, "'%s' has no video stream", path.c_str());
    }
    if (!(info.fps > 0 && info.fps < 10000)) {
      return Status::error(StatusCode::kInvalidArgument,
                           "'%s' does not say its frame rate: give it with --fps", path.c_str());
    }
  } catch (const cv::Exception& e) {
    return Status::error(StatusCode::kDataLoss, "'%s' cannot be read as a video: %s", path.c_str(),
                         e.what());
  }
  return source;
}

Status OpenCvVideoSource::next(Frame& frame) {
  try {
    if (!capture_.read(bgr_) || bgr_.empty()) {
      if (sequence_ == 0) {
        return Status::error(StatusCode::kDataLoss, "'%s' holds no decodable frame", path_.c_str());
      }
      if (ends_early(sequence_, info_.frame_count)) {
        return Status::error(StatusCode::kDataLoss,
                             "'%s' is truncated: it ends after %llu of its %lld frames",
                             path_.c_str(), static_cast<unsigned long long>(sequence_),
                             static_cast<long long>(info_.frame_count));
      }
      return Status::error(StatusCode::kEndOfStream, "end of video");
    }
    if (bgr_.cols != info_.width || bgr_.rows != info_.height) {
      return Status::error(StatusCode::kDataLoss, "'%s' changes frame size at frame %llu",
                           path_.c_str(), static_cast<unsigned long long>(sequence_));
    }
    frame.u = frame.v = {};
    if (bgr_.channels() == 1) {
      bgr_.copyTo(gray_);
    } else {
      cv::cvtColor(bgr_, gray_, cv::COLOR_BGR2GRAY);  // BT.601 luma, as the camera's Y plane
      chroma_.convert(bgr_);
      frame.u = chroma_.u();
      frame.v = chroma_.v();
    }
  } catch (const cv::Exception& e) {
    return Status::error(StatusCode::kDataLoss, "'%s' is corrupt at frame %llu: %s", path_.c_str(),
                         static_cast<unsigned long long>(sequence_), e.what());
  }
  frame.luma = {gray_.ptr<const std::uint8_t>(0), gray_.cols, gray_.rows,
                static_cast<std::ptrdiff_t>(gray_.step[0])};
  frame.timestamp_ns = static_cast<std::int64_t>(static_cast<double>(sequence_) * 1e9 / info_.fps);
  frame.sequence = sequence_++;
  return Status::ok();
}

}  // namespace stridecam
