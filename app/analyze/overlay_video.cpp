#include "app/analyze/overlay_video.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#if defined(STRIDECAM_OFFLINE_TOOLS)
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "algo/pipeline/tracked_undistortion.hpp"
#include "drivers/camera/open_video.hpp"
#endif

namespace stridecam {

#if defined(STRIDECAM_OFFLINE_TOOLS)
namespace {

const cv::Scalar kSideColour[2] = {{43, 57, 192}, {176, 98, 32}};  // BGR: right red, left blue
const cv::Scalar kBodyColour{60, 200, 60};
const cv::Scalar kLowFitColour{34, 126, 230};  // BGR: orange, as report.html's shading

// Image positions of undistorted measurements (unchanged without a lens).
class ImagePoints {
 public:
  explicit ImagePoints(const std::optional<CameraCalibration>& lens) : lens_(lens) {}
  cv::Point2f operator()(PixelPoint p) const {
    if (lens_) p = distorted_point(*lens_, p);
    return {p.x, p.y};
  }

 private:
  const std::optional<CameraCalibration>& lens_;
};

void draw_model(cv::Mat& img, const TrackedFrame& f, const ImagePoints& image) {
  const auto at = [&](const TrackedFrame& t, Joint j) { return image(t.joint(j)); };
  const cv::Point2f hip_mid = 0.5f * (at(f, Joint::kRightHip) + at(f, Joint::kLeftHip));
  cv::line(img, hip_mid, at(f, Joint::kNeck), kBodyColour, 2, cv::LINE_AA);
  cv::line(img, hip_mid, at(f, Joint::kLumbosacral), kBodyColour, 2, cv::LINE_AA);
  // The far leg first, so the near one is drawn over it.
  for (int side : {kLeft, kRight}) {
    const bool r = side == kRight;
    const Joint chain[] = {
        r ? Joint::kRightHip : Joint::kLeftHip, r ? Joint::kRightKnee : Joint::kLeftKnee,
        r ? Joint::kRightAnkle : Joint::kLeftAnkle, r ? Joint::kRightHeel : Joint::kLeftHeel,
        r ? Joint::kRightToe : Joint::kLeftToe};
    for (int i = 0; i + 1 < 5; ++i)
      cv::line(img, at(f, chain[i]), at(f, chain[i + 1]), kSideColour[side], 2, cv::LINE_AA);
    cv::line(img, at(f, chain[2]), at(f, chain[4]), kSideColour[side], 1, cv::LINE_AA);
    for (const Joint j : chain)
      cv::circle(img, at(f, j), 3, kSideColour[side], cv::FILLED, cv::LINE_AA);
  }
}

// Top right: the frame's fit quality as a bar and a number, orange below
// kLowFit; "not tracked" for a frame without a pose.
void draw_fit(cv::Mat& img, const TrackedFrame* f) {
  constexpr int kBarW = 120, kBarH = 10, kMargin = 10;
  const cv::Point origin{img.cols - kBarW - kMargin, kMargin};
  const cv::Scalar grey{160, 160, 160};
  if (f == nullptr || !f->valid) {
    cv::putText(img, "not tracked", {origin.x, origin.y + kBarH + 18}, cv::FONT_HERSHEY_SIMPLEX,
                0.5, grey, 1, cv::LINE_AA);
    return;
  }
  const float fit = f->fit < 0 ? 0.0F : (f->fit > 1 ? 1.0F : f->fit);
  const cv::Scalar colour = fit < kLowFit ? kLowFitColour : kBodyColour;
  cv::rectangle(img, {origin, cv::Size{kBarW, kBarH}}, grey, 1);
  cv::rectangle(img, {origin, cv::Size{static_cast<int>(std::lround(fit * kBarW)), kBarH}}, colour,
                cv::FILLED);
  char label[32];
  std::snprintf(label, sizeof label, "fit %.2f", static_cast<double>(fit));
  cv::putText(img, label, {origin.x, origin.y + kBarH + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, colour,
              1, cv::LINE_AA);
}

}  // namespace

Status write_overlay_video(const OverlayRequest& request, std::span<const TrackedFrame> frames,
                           const GaitAnalysis& analysis) {
  auto opened = open_video(request.video_path, request.fps_override);
  if (!opened) return opened.status();
  FrameSource& source = *opened.value();
  const VideoInfo& info = source.info();
  const std::filesystem::path out(request.out_path);
  const std::filesystem::path partial =
      out.parent_path() / ("." + out.stem().string() + ".partial" + out.extension().string());
  cv::VideoWriter writer;
  try {
    writer.open(partial.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), info.fps,
                {info.width, info.height});
  } catch (const cv::Exception&) {
  }
  if (!writer.isOpened()) {
    return Status::error(StatusCode::kIoError, "cannot write the overlay video '%s'",
                         request.out_path.c_str());
  }
  const ImagePoints image(request.lens);
  constexpr int kBeltStepPx = 16;  // the belt line in pieces, which a lens bends
  cv::Mat bgr;
  Frame frame;
  std::size_t index = 0;
  char label[48];
  for (;; ++index) {
    const Status s = source.next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    if (!s) return s;
    const cv::Mat gray(frame.luma.height, frame.luma.width, CV_8UC1,
                       const_cast<std::uint8_t*>(frame.luma.data),
                       static_cast<std::size_t>(frame.luma.stride));
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    const auto belt_y = [&](int x) {  // the belt's row at column x, with its slope
      return static_cast<float>(analysis.belt_line_y_px +
                                analysis.belt_slope * (x - analysis.belt_pivot_x_px));
    };
    for (int x = 0; x < bgr.cols; x += kBeltStepPx) {
      const int next = x + kBeltStepPx;
      cv::line(bgr, image({static_cast<float>(x), belt_y(x)}),
               image({static_cast<float>(next), belt_y(next)}), {0, 200, 255}, 1);
    }
    if (index < frames.size() && frames[index].valid) draw_model(bgr, frames[index], image);
    draw_fit(bgr, index < frames.size() ? &frames[index] : nullptr);
    int row = 0;
    for (const GaitEvent& e : analysis.events) {
      const double since_s = static_cast<double>(index) / analysis.fps - e.time_s;
      if (since_s < 0 || since_s > 0.15) continue;
      std::snprintf(label, sizeof label, "%s %s", e.side == kRight ? "right" : "left",
                    e.type == GaitEventType::kFootStrike ? "foot strike" : "toe-off");
      cv::putText(bgr, label, {10, 24 + 22 * row++}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
                  kSideColour[e.side], 2, cv::LINE_AA);
    }
    writer.write(bgr);
  }
  writer.release();
  std::error_code ec;
  std::filesystem::rename(partial, out, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    return Status::error(StatusCode::kIoError, "cannot finish the overlay video '%s'",
                         request.out_path.c_str());
  }
  return Status::ok();
}

#else

Status write_overlay_video(const OverlayRequest& request, std::span<const TrackedFrame>,
                           const GaitAnalysis&) {
  return Status::error(StatusCode::kUnavailable,
                       "--overlay needs the host build's OpenCV video writer (cannot write '%s')",
                       request.out_path.c_str());
}

#endif

}  // namespace stridecam
