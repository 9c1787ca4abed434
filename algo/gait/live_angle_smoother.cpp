#include "algo/gait/live_angle_smoother.hpp"

#include "algo/body/range_of_motion.hpp"
#include "algo/gait/gait_defaults.hpp"

namespace stridecam {
namespace {

float* channel(SegmentAngles& s, int c) {
  float* const all[] = {&s.trunk_deg,        &s.pelvis_deg,        &s.thigh_deg[kRight],
                        &s.thigh_deg[kLeft], &s.shank_deg[kRight], &s.shank_deg[kLeft],
                        &s.foot_deg[kRight], &s.foot_deg[kLeft]};
  return all[c];
}

}  // namespace

Status LiveAngleSmoother::configure(double fps, double cutoff_hz, int lag_frames) {
  FixedLagSmootherConfig c;
  c.sample_rate_hz = fps;
  c.cutoff_hz = cutoff_hz > 0 ? cutoff_hz : kAngleSmoothingCutoffHz;
  c.lag_samples = lag_frames >= 0 ? lag_frames : live_smoothing_lag_frames(fps);
  c.max_gap_samples = static_cast<int>(kMaxFilledGapS * fps);
  for (FixedLagSmoother& s : channels_)
    STRIDECAM_RETURN_IF_ERROR(s.configure(c));
  reset();
  return Status::ok();
}

void LiveAngleSmoother::reset() {
  for (FixedLagSmoother& s : channels_)
    s.reset();
  have_previous_ = false;
  pushed_ = 0;
  out_of_range_frames_ = 0;
}

LiveSmoothedFrame LiveAngleSmoother::push(bool valid, const SegmentAngles& angles) {
  LiveSmoothedFrame out;
  out.frame = pushed_++ - channels_[0].lag();
  out.valid = true;
  SegmentAngles in = angles;
  for (int c = 0; c < kChannels; ++c) {
    double v = *channel(in, c);
    if (valid && have_previous_) {
      while (v - previous_[c] > 180.0)
        v -= 360.0;
      while (v - previous_[c] < -180.0)
        v += 360.0;
    }
    if (valid) previous_[c] = v;
    const SmoothedSample s = channels_[c].push(valid, v);
    out.valid = out.valid && s.valid;
    *channel(out.angles, c) = static_cast<float>(wrap_deg(s.value));  // smoothed, then wrapped
  }
  have_previous_ = have_previous_ || valid;
  // The final guard: impossible joints make the frame invalid, never clamped.
  if (out.valid && !within_range_of_motion(joint_angles_from(out.angles), RangeOfMotion{})) {
    out.valid = false;
    ++out_of_range_frames_;
  }
  if (!out.valid) out.angles = SegmentAngles{};
  return out;
}

}  // namespace stridecam
