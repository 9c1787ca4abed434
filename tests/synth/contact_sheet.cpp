// Contact sheet: 8 frames evenly over one stride of the clip, tiled 4x2.
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/synth/clip_renderer.hpp"

namespace stridecam::synth {

Status write_contact_sheet(const ClipOptions& o, const std::filesystem::path& png) {
  STRIDECAM_RETURN_IF_ERROR(validate_options(o));
  Motion motion;
  STRIDECAM_RETURN_IF_ERROR(load_prepared_motion(o, &motion));
  MotionLoop loop;
  STRIDECAM_RETURN_IF_ERROR(loop.configure(&motion));
  try {
    ClipOptions opts = o;
    // Long enough for the empty lead-in plus two strides, whatever --seconds says.
    opts.seconds = o.empty_s + 3.0 + 1.0 / o.fps;
    ClipRenderer r;
    STRIDECAM_RETURN_IF_ERROR(r.configure(opts, &motion, &loop));
    const double from = r.loop_time(r.empty_frames());
    std::vector<GaitEvent> ev = loop.events_between(from, from + 3.0);
    std::vector<double> strikes;
    for (const GaitEvent& e : ev)
      if (e.side == kRight && e.foot_strike) strikes.push_back(e.time_s);
    if (strikes.size() < 2)
      return Status::error(StatusCode::kInvalidArgument, "no complete stride for a contact sheet");
    const double t0 = strikes[0] + opts.empty_s - opts.phase_offset_s;
    const double stride = strikes[1] - strikes[0];
    const int tw = o.width, th = o.height;
    cv::Mat sheet(2 * th, 4 * tw, CV_8UC3, cv::Scalar(0, 0, 0));
    FrameTruth truth;
    for (int k = 0; k < 8; ++k) {
      const int frame = static_cast<int>(std::lround((t0 + stride * k / 8.0) * o.fps));
      r.render(frame, &truth);
      cv::Mat tile = sheet(cv::Rect((k % 4) * tw, (k / 4) * th, tw, th));
      r.frame().copyTo(tile);
      char label[96];
      std::snprintf(label, sizeof label, "%s  frame %d  %d%% stride  knee R %.0f L %.0f",
                    o.scenario.c_str(), frame, k * 100 / 8, truth.angles[kRKneeJoint],
                    truth.angles[kLKneeJoint]);
      const double fs = 0.35 * th / 240.0;
      cv::putText(tile, label, cv::Point(6, static_cast<int>(18 * th / 240.0)),
                  cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::putText(tile, label, cv::Point(6, static_cast<int>(18 * th / 240.0)),
                  cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
      cv::rectangle(tile, cv::Rect(0, 0, tw, th), cv::Scalar(0, 0, 0), 2);
    }
    if (!cv::imwrite(png.string(), sheet))
      return Status::error(StatusCode::kIoError, "cannot write contact sheet '%s'", png.c_str());
  } catch (const cv::Exception& e) {
    return Status::error(StatusCode::kInternal, "OpenCV failed on the contact sheet: %s", e.what());
  }
  return Status::ok();
}

}  // namespace stridecam::synth
