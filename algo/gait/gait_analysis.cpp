#include "algo/gait/gait_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "algo/body/range_of_motion.hpp"
#include "algo/core/math_constants.hpp"
#include "algo/gait/belt_line.hpp"
#include "algo/gait/belt_slope.hpp"
#include "algo/gait/belt_speed.hpp"
#include "algo/gait/gait_defaults.hpp"
#include "algo/gait/noise_level.hpp"
#include "algo/gait/series_smoother.hpp"

namespace stridecam {
namespace {

// A camera rolled by this much or more is worth a note (the mount can be levelled).
constexpr double kRollNoteDeg = 1.0;

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double distance(const PixelPoint& a, const PixelPoint& b) {
  return std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y));
}

const Joint kHeel[2] = {Joint::kRightHeel, Joint::kLeftHeel};
const Joint kToe[2] = {Joint::kRightToe, Joint::kLeftToe};
const Joint kHip[2] = {Joint::kRightHip, Joint::kLeftHip};
const Joint kKnee[2] = {Joint::kRightKnee, Joint::kLeftKnee};
const Joint kAnkle[2] = {Joint::kRightAnkle, Joint::kLeftAnkle};

// The ball of the foot (metatarsal heads) on the heel-toe sole line: what a
// forefoot strike lands on and what the foot rolls over before toe-off.
PixelPoint ball_of(const TrackedFrame& f, int s) {
  const PixelPoint heel = f.joint(kHeel[s]), toe = f.joint(kToe[s]);
  return {static_cast<float>(ball_of_foot(heel.x, toe.x)),
          static_cast<float>(ball_of_foot(heel.y, toe.y))};
}

double noise_sigma_px(const std::vector<double>& y) {
  std::vector<double> d2;
  for (std::size_t i = 2; i < y.size(); ++i)
    if (std::isfinite(y[i]) && std::isfinite(y[i - 1]) && std::isfinite(y[i - 2]))
      d2.push_back(std::abs(y[i] - 2 * y[i - 1] + y[i - 2]));
  return noise_sigma_from_second_differences(d2);
}

// Spline-smoothed copy of one coordinate series (NaN where untracked).
std::vector<double> smooth_foot_points(const std::vector<double>& y, double fps, double cutoff_hz) {
  std::vector<std::uint8_t> valid(y.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    valid[i] = std::isfinite(y[i]) ? 1 : 0;
  std::vector<double> in(y), out(y.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!valid[i]) in[i] = 0;
  std::vector<std::uint8_t> out_valid(y.size());
  if (!smooth_series(in, valid, {fps, cutoff_hz, kMaxFilledGapS}, out, out_valid).is_ok()) return y;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!out_valid[i]) out[i] = NAN;  // short gaps are bridged, long ones stay empty
  return out;
}

// +1 when the runner faces right in the image, -1 left: where the toes point.
double image_facing(std::span<const TrackedFrame> frames) {
  std::vector<double> toe_ahead;
  for (const TrackedFrame& f : frames)
    if (f.valid)
      for (int s = 0; s < 2; ++s)
        toe_ahead.push_back(static_cast<double>(f.joint(kToe[s]).x) - f.joint(kHeel[s]).x);
  return median(toe_ahead) < 0 ? -1.0 : 1.0;
}

// Per side, the speed of the foot's middle (heel-toe midpoint, smoothed as
// the contact points are) towards the runner's facing, pixels per frame; NaN
// where untracked.
void forward_foot_speeds(std::span<const TrackedFrame> frames, double fps, double cutoff_hz,
                         std::vector<double> out[2]) {
  const std::size_t n = frames.size();
  std::vector<double> x[2];
  for (int s = 0; s < 2; ++s) {
    x[s].assign(n, kNaN);
    for (std::size_t i = 0; i < n; ++i) {
      if (!frames[i].valid) continue;
      const PixelPoint heel = frames[i].joint(kHeel[s]), toe = frames[i].joint(kToe[s]);
      x[s][i] = 0.5 * (static_cast<double>(heel.x) + toe.x);
    }
  }
  const double facing = image_facing(frames);
  for (int s = 0; s < 2; ++s) {
    const std::vector<double> smooth = smooth_foot_points(x[s], fps, cutoff_hz);
    out[s].assign(n, kNaN);
    for (std::size_t i = 1; i + 1 < n; ++i)
      out[s][i] = facing * 0.5 * (smooth[i + 1] - smooth[i - 1]);  // NaN propagates
  }
}

// The belt's speed in pixels per frame: the median backward speed of the
// feet while on the belt (NaN if no frame is).
double belt_px_per_frame(const std::vector<double> clearance[2],
                         const std::vector<double> forward[2], double contact_threshold) {
  std::vector<double> backward;
  for (int s = 0; s < 2; ++s)
    for (std::size_t i = 0; i < clearance[s].size(); ++i)
      if (clearance[s][i] < contact_threshold && std::isfinite(forward[s][i]))
        backward.push_back(-forward[s][i]);
  return median(backward);
}

// The segment angles smoothed and measured from the belt's vertical (a
// camera rolled by roll_deg: belt_level_correction_deg).
Status smooth_angles(std::span<const TrackedFrame> frames, double fps, double roll_deg,
                     GaitAnalysis& out) {
  const std::size_t n = frames.size();
  std::vector<std::uint8_t> valid(n);
  for (std::size_t i = 0; i < n; ++i)
    valid[i] = frames[i].valid ? 1 : 0;
  out.angles.assign(n, SegmentAngles{});
  out.angles_valid.assign(n, 0);
  std::vector<double> raw(n), smooth(n);
  std::vector<std::uint8_t> smooth_valid(n);
  for (int c = 0; c < kSegmentAngleChannels; ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      raw[i] = segment_angle(frames[i].angles, c) + belt_level_correction_deg(c, roll_deg);
    }
    // Smoothed unwrapped (continuous through +-180), then wrapped back.
    STRIDECAM_RETURN_IF_ERROR(smooth_angle_series_deg(
        raw, valid, {fps, kAngleSmoothingCutoffHz, kMaxFilledGapS}, smooth, smooth_valid));
    for (std::size_t i = 0; i < n; ++i) {
      segment_angle(out.angles[i], c) = static_cast<float>(smooth[i]);
      out.angles_valid[i] = smooth_valid[i];  // the same mask for every channel
    }
  }
  // The final guard: a frame whose joints are impossible is output invalid.
  const RangeOfMotion range;
  out.out_of_range_frames = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (out.angles_valid[i] && !within_range_of_motion(joint_angles_from(out.angles[i]), range)) {
      out.angles_valid[i] = 0;
      ++out.out_of_range_frames;
    }
  }
  return Status::ok();
}

std::vector<double> both_sides(const std::vector<double> series[2]) {
  std::vector<double> all;
  for (int s = 0; s < 2; ++s)
    all.insert(all.end(), series[s].begin(), series[s].end());
  return all;
}

// The tracked foot points of both sides (rows, and columns for the belt's
// slope; NaN where untracked), and every tracked frame's foot and leg lengths.
struct FootSeries {
  std::vector<double> heel[2], ball[2], heel_x[2], ball_x[2], foot_len, leg_len;
};

FootSeries foot_series(std::span<const TrackedFrame> frames) {
  const std::size_t n = frames.size();
  FootSeries out;
  for (int s = 0; s < 2; ++s) {
    for (std::vector<double>* v : {&out.heel[s], &out.ball[s], &out.heel_x[s], &out.ball_x[s]})
      v->assign(n, kNaN);
    for (std::size_t i = 0; i < n; ++i) {
      const TrackedFrame& f = frames[i];
      if (!f.valid) continue;
      const PixelPoint heel = f.joint(kHeel[s]), ball = ball_of(f, s);
      out.heel[s][i] = heel.y;
      out.ball[s][i] = ball.y;
      out.heel_x[s][i] = heel.x;
      out.ball_x[s][i] = ball.x;
      out.foot_len.push_back(distance(f.joint(kHeel[s]), f.joint(kToe[s])));
      out.leg_len.push_back(distance(f.joint(kHip[s]), f.joint(kKnee[s])) +
                            distance(f.joint(kKnee[s]), f.joint(kAnkle[s])));
    }
  }
  return out;
}

// The belt's slope in the image (belt_slope.hpp) from the four sole points,
// and their rows measured from a belt of that slope through the feet's median
// column: y - slope * (x - pivot), so a rolled camera's belt reads level.
void level_foot_rows(FootSeries& f, GaitAnalysis& out) {
  const SolePointTrack tracks[4] = {{f.heel_x[0], f.heel[0]},
                                    {f.ball_x[0], f.ball[0]},
                                    {f.heel_x[1], f.heel[1]},
                                    {f.ball_x[1], f.ball[1]}};
  const auto slope = find_belt_slope(tracks, kBeltSlopeSigmaPerFootLength * median(f.foot_len));
  out.belt_slope = slope ? slope->dy_per_dx : 0.0;
  std::vector<double> xs = both_sides(f.heel_x);
  std::erase_if(xs, [](double x) { return !std::isfinite(x); });
  out.belt_pivot_x_px = xs.empty() ? 0.0 : median(xs);
  for (int s = 0; s < 2; ++s) {
    for (std::size_t i = 0; i < f.heel[s].size(); ++i) {
      f.heel[s][i] -= out.belt_slope * (f.heel_x[s][i] - out.belt_pivot_x_px);
      f.ball[s][i] -= out.belt_slope * (f.ball_x[s][i] - out.belt_pivot_x_px);
    }
  }
}

// The points' noise (the noisiest of the four series), then the points smoothed.
double smooth_foot_series(FootSeries& f, double fps, double cutoff_hz) {
  double sigma = 0;
  for (int s = 0; s < 2; ++s)
    sigma = std::max({sigma, noise_sigma_px(f.heel[s]), noise_sigma_px(f.ball[s])});
  for (int s = 0; s < 2; ++s) {
    f.heel[s] = smooth_foot_points(f.heel[s], fps, cutoff_hz);
    f.ball[s] = smooth_foot_points(f.ball[s], fps, cutoff_hz);
  }
  return sigma;
}

std::vector<double> hip_midpoint_x(std::span<const TrackedFrame> frames) {
  std::vector<double> hip_x(frames.size(), kNaN);
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].valid) hip_x[i] = 0.5 * (frames[i].joint(kHip[0]).x + frames[i].joint(kHip[1]).x);
  return hip_x;
}

// Clearances from each foot point's own stance level over the surrounding
// stride or so (the far foot lands higher in the image: belt_line.hpp).
// Where a foot has too few samples, its level over the clip, else both feet's.
void foot_clearances(const FootSeries& f, double heel_level_px, double ball_level_px, double fps,
                     std::vector<double> clearance[2]) {
  const auto half_window = static_cast<std::size_t>(std::lround(kStanceLevelHalfWindowS * fps));
  auto level_of = [&](const std::vector<double>& y, double both) {
    const auto own = find_belt_line(y);
    return rolling_belt_line(y, half_window, own ? own->y_px : both);
  };
  const std::size_t n = f.heel[0].size();
  for (int s = 0; s < 2; ++s) {
    const std::vector<double> heel_at = level_of(f.heel[s], heel_level_px);
    const std::vector<double> ball_at = level_of(f.ball[s], ball_level_px);
    clearance[s].assign(n, kNaN);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(f.heel[s][i]))
        clearance[s][i] = std::min(heel_at[i] - f.heel[s][i], ball_at[i] - f.ball[s][i]);
  }
}

// The thresholds of the event detector; a belt times the strikes by its motion.
GaitEventOptions event_options(const GaitAnalysis& out, double fps, double smoothed_sigma,
                               double belt_px_per_frame) {
  GaitEventOptions o;
  o.fps = fps;
  o.contact_threshold = out.contact_threshold_px;
  o.leave_threshold = out.contact_threshold_px + kContactLeaveNoiseSigmas * smoothed_sigma;
  o.toe_off_threshold =
      std::max(out.contact_threshold_px, kToeOffClearancePerFootLength * out.foot_length_px);
  // A belt carries the stance foot back; on the ground it stands still.
  const double belt = belt_px_per_frame;
  if (out.treadmill && std::isfinite(belt) &&
      belt * fps >= kMinBeltSpeedFootLengthsPerS * out.foot_length_px) {
    o.landed_speed = kLandedSpeedPerBeltSpeed * belt;
    o.landed_lead_s = kLandedLeadS;
  }
  return o;
}

// Belt line, foot clearances and the events. The heel and the toe each get
// their own stance level (as each marker does in the RBDS001 test): a model's
// sole points need not both touch the belt line, only return to one level
// every stance.
Status find_events(std::span<const TrackedFrame> frames, double fps,
                   std::optional<bool> treadmill_given, GaitAnalysis& out,
                   std::vector<ContactInterval> contacts[2]) {
  FootSeries feet = foot_series(frames);
  level_foot_rows(feet, out);
  const double foot_cutoff_hz = foot_smoothing_cutoff_hz(fps);
  const double sigma = smooth_foot_series(feet, fps, foot_cutoff_hz);
  const auto heel_level = find_belt_line(both_sides(feet.heel));
  const auto ball_level = find_belt_line(both_sides(feet.ball));
  if (!heel_level || !ball_level) {
    return Status::error(StatusCode::kNotFound,
                         "the runner was tracked in only %lld of %zu frames, too few to find the "
                         "line the feet land on",
                         static_cast<long long>(out.valid_frames), frames.size());
  }
  out.belt_line_y_px = std::max(heel_level->y_px, ball_level->y_px);
  out.foot_length_px = median(feet.foot_len);
  out.leg_length_px = median(feet.leg_len);
  out.treadmill = treadmill_given ? *treadmill_given
                                  : looks_like_treadmill(hip_midpoint_x(frames), out.leg_length_px);
  // The spline's gain 1 / (1 + (f/fc)^4) leaves this much white-noise variance.
  const double smoothed_sigma =
      sigma * std::sqrt(std::min(1.0, 2.0 * foot_cutoff_hz / fps * 0.8330));
  out.contact_threshold_px = std::max(kContactThresholdPerFootLength * out.foot_length_px,
                                      kContactThresholdNoiseSigmas * smoothed_sigma);
  std::vector<double> clearance[2];
  foot_clearances(feet, heel_level->y_px, ball_level->y_px, fps, clearance);
  std::vector<double> forward[2];
  forward_foot_speeds(frames, fps, foot_cutoff_hz, forward);
  const GaitEventOptions o = event_options(
      out, fps, smoothed_sigma, belt_px_per_frame(clearance, forward, out.contact_threshold_px));
  auto events = detect_gait_events(clearance[0], clearance[1], o, forward[0], forward[1]);
  if (!events) return events.status();
  out.events = std::move(events.value());
  for (int s = 0; s < 2; ++s)
    contacts[s] = find_contacts(clearance[s], o, forward[s]);
  return Status::ok();
}

void find_scale_and_speed(std::span<const TrackedFrame> frames, const AnalysisScene& scene,
                          const std::vector<ContactInterval> contacts[2], GaitAnalysis& out) {
  out.px_per_m = kNaN;
  if (scene.px_per_m) {
    out.scale_source = ScaleSource::kCalibration;
    out.px_per_m = *scene.px_per_m;
  } else if (scene.subject_height_m && std::isfinite(out.leg_length_px)) {
    out.scale_source = ScaleSource::kSubjectHeight;
    out.px_per_m = px_per_m_from_leg_length(out.leg_length_px, *scene.subject_height_m);
  }
  out.belt_speed_mps = kNaN;  // out.treadmill: decided by find_events
  if (!out.treadmill) {
    out.notes.push_back(
        "not a treadmill: the runner travels across the image, so belt speed, stride and step "
        "length and stride angle are not reported");
    return;
  }
  if (scene.belt_speed_mps) {
    out.belt_speed_source = BeltSpeedSource::kGiven;
    out.belt_speed_mps = *scene.belt_speed_mps;
    return;
  }
  if (out.scale_source == ScaleSource::kNone) {
    out.notes.push_back(std::string(kNoteNoBeltSpeedNorScale));
    return;
  }
  std::vector<double> speeds;
  for (int s = 0; s < 2; ++s) {
    std::vector<double> foot_x(frames.size(), kNaN);
    for (std::size_t i = 0; i < frames.size(); ++i)
      if (frames[i].valid)
        foot_x[i] = 0.5 * (frames[i].joint(kHeel[s]).x + frames[i].joint(kToe[s]).x);
    if (auto v = stance_foot_velocity_px_per_s(foot_x, contacts[s], out.fps))
      // Along a sloped belt the foot travels its x travel times sqrt(1 + slope^2).
      speeds.push_back(std::abs(*v) * std::hypot(1.0, out.belt_slope) / out.px_per_m);
  }
  if (speeds.empty()) {
    out.notes.push_back("no belt speed: no stance long enough to measure the belt's motion");
    return;
  }
  out.belt_speed_source = BeltSpeedSource::kEstimated;
  out.belt_speed_mps = 0;
  for (double v : speeds)
    out.belt_speed_mps += v / static_cast<double>(speeds.size());
}

}  // namespace

Result<GaitAnalysis> analyze_gait(std::span<const TrackedFrame> frames,
                                  const AnalysisScene& scene) {
  if (!(scene.fps > 0)) {
    return Status::error(StatusCode::kInvalidArgument, "the video has no frame rate");
  }
  GaitAnalysis out;
  out.fps = scene.fps;
  out.frames = static_cast<std::int64_t>(frames.size());
  for (const TrackedFrame& f : frames)
    out.valid_frames += f.valid ? 1 : 0;
  if (out.valid_frames == 0) {
    return Status::error(StatusCode::kNotFound, "no runner was found in the video");
  }
  if (scene.fps < kMinMeasuredFps) {
    char note[192];
    std::snprintf(note, sizeof note,
                  "at %.0f fps, below the %.0f fps the tracking and the gait events were measured "
                  "at, treat the angles and parameters as rough",
                  scene.fps, kMinMeasuredFps);
    out.notes.push_back(note);
  }
  std::vector<ContactInterval> contacts[2];
  STRIDECAM_RETURN_IF_ERROR(find_events(frames, scene.fps, scene.treadmill, out, contacts));
  // The segment angles are levelled by the camera's roll: the scene's lines
  // show it (0.26 degrees off on dev against 0.64 for the tracked feet), the
  // feet when the scene has none. The feet's own slope still levels their
  // rows: it is the line they were tracked along (dev, the scene's slope
  // there instead: event MAE 10.93 -> 11.10 ms, missed 94 -> 99).
  out.camera_roll_deg = scene.scene_slope && std::isfinite(*scene.scene_slope)
                            ? std::atan(*scene.scene_slope) * kDegPerRad
                            : std::atan(out.belt_slope) * kDegPerRad;
  const double roll_deg = belt_roll_deg(out);
  STRIDECAM_RETURN_IF_ERROR(smooth_angles(frames, scene.fps, roll_deg * image_facing(frames), out));
  if (std::abs(roll_deg) >= kRollNoteDeg) {
    char note[224];
    std::snprintf(note, sizeof note,
                  "the belt runs %.1f degrees off level in the image (the camera is rolled): "
                  "contacts are measured along the belt and segment angles from its vertical",
                  std::abs(roll_deg));
    out.notes.push_back(note);
  }
  find_scale_and_speed(frames, scene, contacts, out);
  std::optional<double> speed;
  if (std::isfinite(out.belt_speed_mps)) speed = out.belt_speed_mps;
  out.strides = strides_from_events(out.events, speed);
  if (!out.strides.empty()) {
    out.all = summarize_strides(out.strides, std::nullopt);
    out.side[kRight] = summarize_strides(out.strides, kRight);
    out.side[kLeft] = summarize_strides(out.strides, kLeft);
    return out;
  }
  // A runner passing by may show whole steps but no complete stride.
  const std::vector<Stride> steps = steps_from_events(out.events, speed);
  if (steps.empty()) {
    return Status::error(StatusCode::kNotFound,
                         "the runner never completes a step in the video (%zu gait events "
                         "found; a step needs a foot strike, its toe-off and the other foot's "
                         "strike)",
                         out.events.size());
  }
  out.all = summarize_strides(steps, std::nullopt);
  out.side[kRight] = summarize_strides(steps, kRight);
  out.side[kLeft] = summarize_strides(steps, kLeft);
  for (GaitParameters* p : {&out.all, &out.side[kRight], &out.side[kLeft]}) {
    p->steps = p->strides;
    p->strides = 0;
  }
  char note[192];
  std::snprintf(note, sizeof note,
                "no complete stride in the video: the parameters come from %d whole step%s, a "
                "stride taken as two steps; no gait-cycle curves",
                out.all.steps, out.all.steps == 1 ? "" : "s");
  out.notes.push_back(note);
  return out;
}

}  // namespace stridecam
