#include "algo/gait/live_gait_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "algo/core/math_constants.hpp"
#include "algo/gait/belt_line.hpp"
#include "algo/gait/belt_slope.hpp"
#include "algo/gait/noise_level.hpp"

namespace stridecam {
namespace {

constexpr std::size_t kSecondDifferenceCapacity = 512;
constexpr std::size_t kLevelCapacity = 1024;
constexpr std::size_t kFootLengthCapacity = 256;
constexpr int kMaxTaps = 9;
// One search of the belt's slope spread over this many statistics updates (2 s
// at the default 0.25 s), so no update costs more than a few of its slopes.
constexpr int kSlopeScanUpdates = 8;
constexpr int kCoarseSlopes = static_cast<int>(2 * kMaxBeltSlope / kBeltSlopeCoarseStep + 0.5) + 1;
constexpr int kSlopesPerUpdate = (kCoarseSlopes + kSlopeScanUpdates - 1) / kSlopeScanUpdates;

// Binomial kernel order n (n + 1 taps) has gain cos^n(pi f / fps); the largest
// even n up to 8 whose half-gain frequency stays at or above the offline foot
// smoothing's cutoff (at least [1 2 1]).
int binomial_taps(double fps) {
  int taps = 3;
  for (int n = 4; n <= kMaxTaps - 1; n += 2) {
    const double half_gain_hz = fps / std::numbers::pi * std::acos(std::pow(0.5, 1.0 / n));
    if (half_gain_hz < kFootSmoothingCutoffHz) break;
    taps = n + 1;
  }
  return taps;
}

// Time and frame where the clearance crosses the threshold between two samples.
void crossing(double c0, double t0, double f0, double c1, double t1, double f1, double threshold,
              double* time_s, double* frame) {
  const double d = c0 - c1;
  const double u = d == 0 ? 0.5 : std::clamp((c0 - threshold) / d, 0.0, 1.0);
  *time_s = t0 + u * (t1 - t0);
  *frame = f0 + u * (f1 - f0);
}

}  // namespace

FootPoints foot_points(double heel_x_px, double heel_y_px, double toe_x_px, double toe_y_px) {
  return {heel_y_px,
          ball_of_foot(heel_y_px, toe_y_px),
          std::hypot(toe_x_px - heel_x_px, toe_y_px - heel_y_px),
          0.5 * (heel_x_px + toe_x_px),
          toe_x_px - heel_x_px,
          heel_x_px,
          ball_of_foot(heel_x_px, toe_x_px)};
}

void LiveGaitDetector::Ring::push(double v) {
  values_[next_] = v;
  next_ = (next_ + 1) % limit_;
  count_ = std::min(count_ + 1, limit_);
}

Status LiveGaitDetector::configure(const LiveGaitOptions& options) {
  if (!(options.fps > 0) || !(options.min_contact_s > 0) || !(options.min_swing_s > 0) ||
      !(options.level_window_s > 0) || !(options.statistics_period_s > 0)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "live gait detection needs a frame rate and positive durations");
  }
  options_ = options;
  taps_ = binomial_taps(options.fps);
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < taps_; ++i) {
    // C(n, i) by the multiplicative formula.
    double c = 1;
    for (int k = 1; k <= i; ++k)
      c = c * (taps_ - k) / k;
    weights_[static_cast<std::size_t>(i)] = c;
    sum += c;
  }
  for (int i = 0; i < taps_; ++i) {
    weights_[static_cast<std::size_t>(i)] /= sum;
    sum_sq += weights_[static_cast<std::size_t>(i)] * weights_[static_cast<std::size_t>(i)];
  }
  noise_gain_ = std::sqrt(sum_sq);
  for (Ring& r : second_differences_)
    r.allocate(kSecondDifferenceCapacity);
  for (int side = 0; side < 2; ++side) {
    for (Ring* r :
         {&heel_levels_[side], &ball_levels_[side], &heel_columns_[side], &ball_columns_[side]})
      r->allocate(kLevelCapacity / 2);
  }
  slope_bins_.assign(kBeltSlopeBins, 0.0);
  for (int k = 0; k < 4; ++k) {
    scan_columns_[k].assign(kLevelCapacity / 2, 0.0);
    scan_rows_[k].assign(kLevelCapacity / 2, 0.0);
  }
  foot_lengths_.allocate(kFootLengthCapacity);
  belt_speeds_.allocate(kLevelCapacity);
  scratch_.assign(kLevelCapacity, 0.0);
  // Each foot point has its own level ring (belt_line.hpp: the far foot lands
  // higher in the image): keep the last level_window_s of it.
  const double per_window = options.level_window_s * options.fps;
  level_decimation_ = std::max(1, static_cast<int>(std::ceil(per_window / (kLevelCapacity / 2))));
  const auto kept = static_cast<std::size_t>(std::ceil(per_window / level_decimation_));
  for (int side = 0; side < 2; ++side)
    for (Ring* r :
         {&heel_levels_[side], &ball_levels_[side], &heel_columns_[side], &ball_columns_[side]})
      r->limit_to(kept);
  belt_speeds_.limit_to(2 * kept);
  statistics_period_frames_ =
      std::max(1, static_cast<int>(std::lround(options.statistics_period_s * options.fps)));
  warm_up_frames_ = std::max(20, static_cast<int>(std::lround(options.warm_up_s * options.fps)));
  configured_ = true;
  reset();
  return Status::ok();
}

void LiveGaitDetector::reset() {
  window_count_ = 0;
  raw_history_ = 0;
  for (Ring& r : second_differences_)
    r.clear();
  for (int side = 0; side < 2; ++side) {
    for (Ring* r :
         {&heel_levels_[side], &ball_levels_[side], &heel_columns_[side], &ball_columns_[side]})
      r->clear();
    heel_level_px_[side] = ball_level_px_[side] = 0;
  }
  foot_lengths_.clear();
  belt_speeds_.clear();
  belt_px_per_frame_ = 0;
  belt_slope_ = belt_pivot_x_px_ = 0;
  slope_scan_next_ = 0;
  slope_scan_best_ = slope_scan_best_density_ = 0;
  toe_ahead_sum_px_ = 0;
  level_phase_ = 0;
  frames_since_statistics_ = 0;
  tracked_frames_ = 0;
  levels_ready_ = false;
  threshold_px_ = leave_threshold_px_ = 0;
  toe_off_threshold_px_ = 0;
  for (SideState& s : sides_)
    s = SideState{};
  recent_stride_count_ = recent_stride_next_ = 0;
  event_count_ = stride_count_ = 0;
}

void LiveGaitDetector::push(const LiveGaitSample& sample) {
  event_count_ = stride_count_ = 0;
  if (!configured_) return;
  // Noise from the raw points: second differences of three tracked frames in a row.
  if (!sample.valid) {
    raw_history_ = 0;
  } else {
    if (raw_history_ >= 2) {
      for (int side = 0; side < 2; ++side) {
        const FootPoints& a = sample.feet[side];
        const FootPoints& b = last_raw_[1].feet[side];
        const FootPoints& c = last_raw_[0].feet[side];
        second_differences_[side].push(std::abs(a.heel_y_px - 2 * b.heel_y_px + c.heel_y_px));
        second_differences_[2 + side].push(std::abs(a.ball_y_px - 2 * b.ball_y_px + c.ball_y_px));
      }
    }
    last_raw_[0] = last_raw_[1];
    last_raw_[1] = sample;
    raw_history_ = std::min(raw_history_ + 1, 2);
  }
  smooth_and_step(sample);
}

void LiveGaitDetector::smooth_and_step(const LiveGaitSample& sample) {
  if (window_count_ == taps_) {
    std::move(window_.begin() + 1, window_.begin() + taps_, window_.begin());
    --window_count_;
  }
  window_[static_cast<std::size_t>(window_count_++)] = sample;
  if (window_count_ < taps_) return;
  const LiveGaitSample& centre = window_[static_cast<std::size_t>(taps_ / 2)];
  Smoothed s;
  s.time_s = centre.time_s;
  s.frame = centre.frame;
  // A short gap (untracked frames with tracked ones on both sides inside the
  // kernel) is bridged by the kernel, as the offline spline bridges gaps.
  bool before = false, after = false;
  for (int i = 0; i < taps_; ++i) {
    if (!window_[static_cast<std::size_t>(i)].valid) continue;
    before = before || i < taps_ / 2;
    after = after || i > taps_ / 2;
  }
  s.valid = centre.valid || (before && after);
  if (s.valid) {
    // Untracked neighbours drop out of the kernel, which is renormalised.
    double weight = 0;
    for (int i = 0; i < taps_; ++i) {
      const LiveGaitSample& w = window_[static_cast<std::size_t>(i)];
      if (!w.valid) continue;
      const double k = weights_[static_cast<std::size_t>(i)];
      weight += k;
      for (int side = 0; side < 2; ++side) {
        s.heel[side] += k * w.feet[side].heel_y_px;
        s.ball[side] += k * w.feet[side].ball_y_px;
        s.middle_x[side] += k * w.feet[side].middle_x_px;
        s.heel_x[side] += k * w.feet[side].heel_x_px;
        s.ball_x[side] += k * w.feet[side].ball_x_px;
      }
    }
    for (int side = 0; side < 2; ++side) {
      for (double* v :
           {&s.heel[side], &s.ball[side], &s.middle_x[side], &s.heel_x[side], &s.ball_x[side]})
        *v /= weight;
    }
  }
  if (!s.valid) {
    cut_contacts();
    return;
  }
  learn(s);
  for (int side = 0; side < 2 && centre.valid; ++side) {
    foot_lengths_.push(centre.feet[side].length_px);
    toe_ahead_sum_px_ += centre.feet[side].toe_ahead_x_px;
  }
  if (!levels_ready_) return;
  for (int side = 0; side < 2; ++side)
    step_side(side, s);
}

void LiveGaitDetector::learn(const Smoothed& s) {
  ++tracked_frames_;
  if (level_phase_++ % level_decimation_ == 0) {
    for (int side = 0; side < 2; ++side) {
      heel_levels_[side].push(s.heel[side]);
      ball_levels_[side].push(s.ball[side]);
      heel_columns_[side].push(s.heel_x[side]);
      ball_columns_[side].push(s.ball_x[side]);
    }
  }
  if (++frames_since_statistics_ >= statistics_period_frames_ ||
      (!levels_ready_ && tracked_frames_ >= warm_up_frames_)) {
    frames_since_statistics_ = 0;
    if (tracked_frames_ >= warm_up_frames_) update_statistics();
  }
}

void LiveGaitDetector::update_statistics() {
  auto in_scratch = [&](std::span<const double> values) {
    std::copy(values.begin(), values.end(), scratch_.begin());
    return std::span<double>(scratch_.data(), values.size());
  };
  double sigma = 0;
  for (const Ring& r : second_differences_)
    sigma = std::max(sigma, noise_sigma_from_second_differences(in_scratch(r.values())));
  const std::span<double> lengths = in_scratch(foot_lengths_.values());
  const auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  const double foot_length_px = *middle;  // scratch_ is reused below
  scan_belt_slope(foot_length_px);
  // Each level from its rows measured from the belt of the current slope.
  auto levelled_in_scratch = [&](const Ring& rows, const Ring& columns) {
    const auto y = rows.values(), x = columns.values();
    for (std::size_t i = 0; i < y.size(); ++i)
      scratch_[i] = levelled(y[i], x[i]);
    return std::span<double>(scratch_.data(), y.size());
  };
  for (int side = 0; side < 2; ++side) {
    heel_level_px_[side] =
        belt_line_y_in_place(levelled_in_scratch(heel_levels_[side], heel_columns_[side]));
    ball_level_px_[side] =
        belt_line_y_in_place(levelled_in_scratch(ball_levels_[side], ball_columns_[side]));
  }
  threshold_px_ = std::max(options_.contact_threshold_per_foot_length * foot_length_px,
                           options_.contact_threshold_noise_sigmas * noise_gain_ * sigma);
  leave_threshold_px_ =
      threshold_px_ + std::max(0.0, options_.contact_leave_noise_sigmas) * noise_gain_ * sigma;
  toe_off_threshold_px_ =
      std::max(threshold_px_, options_.toe_off_clearance_per_foot_length * foot_length_px);
  levels_ready_ = threshold_px_ > 0;
  // The belt's speed from the feet on it (none before the levels are known).
  constexpr std::size_t kMinBeltSpeedSamples = 16;
  if (belt_speeds_.size() >= kMinBeltSpeedSamples) {
    const std::span<double> speeds = in_scratch(belt_speeds_.values());
    const auto half = speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2);
    std::nth_element(speeds.begin(), half, speeds.end());
    const bool moving = *half * options_.fps >= kMinBeltSpeedFootLengthsPerS * foot_length_px;
    belt_px_per_frame_ = moving ? *half : 0.0;
  }
}

// A few more slopes of the search under way over the level rings' samples;
// when its grid is done, the fine steps about its best, which becomes the
// belt's slope, and a new search begins. The pivot follows the heels.
void LiveGaitDetector::scan_belt_slope(double foot_length_px) {
  double pivot = 0;
  std::size_t n = 0;
  for (const Ring& r : heel_columns_)
    for (double x : r.values()) {
      pivot += x;
      ++n;
    }
  if (n > 0) belt_pivot_x_px_ = pivot / static_cast<double>(n);
  if (slope_scan_next_ == 0) {  // a new search: its samples
    const Ring* columns[4] = {&heel_columns_[0], &ball_columns_[0], &heel_columns_[1],
                              &ball_columns_[1]};
    const Ring* rows[4] = {&heel_levels_[0], &ball_levels_[0], &heel_levels_[1], &ball_levels_[1]};
    for (int k = 0; k < 4; ++k) {
      const auto x = columns[k]->values(), y = rows[k]->values();
      std::copy(x.begin(), x.end(), scan_columns_[k].begin());
      std::copy(y.begin(), y.end(), scan_rows_[k].begin());
      scan_samples_[k] = y.size();
    }
  }
  SolePointTrack tracks[4];
  for (int k = 0; k < 4; ++k)
    tracks[k] = {{scan_columns_[k].data(), scan_samples_[k]},
                 {scan_rows_[k].data(), scan_samples_[k]}};
  const double sigma = kBeltSlopeSigmaPerFootLength * foot_length_px;
  const int end = std::min(kCoarseSlopes, slope_scan_next_ + kSlopesPerUpdate);
  for (; slope_scan_next_ < end; ++slope_scan_next_) {
    const double b = -kMaxBeltSlope + kBeltSlopeCoarseStep * slope_scan_next_;
    const double d = belt_slope_density(tracks, b, sigma, slope_bins_) - 1e-9 * std::abs(b);
    if (std::isnan(d)) return;  // nothing to see yet (a foot that never moves): level
    if (slope_scan_next_ == 0 || d > slope_scan_best_density_) {
      slope_scan_best_density_ = d;
      slope_scan_best_ = b;
    }
  }
  if (slope_scan_next_ < kCoarseSlopes) return;
  belt_slope_ = best_belt_slope_on_grid(
      tracks, std::max(-kMaxBeltSlope, slope_scan_best_ - kBeltSlopeCoarseStep),
      std::min(kMaxBeltSlope, slope_scan_best_ + kBeltSlopeCoarseStep), kBeltSlopeFineStep, sigma,
      slope_bins_);
  slope_scan_next_ = 0;
}

// One foot's contact as a state machine. The inputs, in the order a sample
// applies them: the first sample after a gap; the clearance crossing the
// Schmitt trigger downwards (land) or upwards (leave); min_swing_s off the
// belt since a leave; min_contact_s on it since a seen landing; a skimming
// foot reaching the landed speed. Then, outside a sample: a cut (tracking
// gap) or the session's end (finish).
//
//   state          input                        next
//   kNoHistory     first sample, on             kUnseenStart (start unseen: no strike)
//                  first sample, off            kSwing
//   kSwing         land                         kLanding; kSkimming if still moving forwards
//   kUnseenStart   leave                        kLiftedUnseen
//   kLanding       on for min_contact_s         kStance, the strike reported
//                  leave                        kLiftedLanding
//   kSkimming      landed speed (or none known) kLanding, the strike timed there
//                  leave                        kLiftedLanding
//   kStance        leave                        kLiftedStance
//   kLifted*       land within min_swing_s      the contact it lifted from (noise in a stance)
//                  land later                   toe-off confirmed*, then as from kSwing
//                  off for min_swing_s          kSwing, toe-off confirmed*
//   any but        finish                       kSwing: a lift's toe-off confirmed*, a
//     kNoHistory                                kLanding's or kSkimming's strike reported
//   any            cut                          as finish, then kNoHistory
//
// * confirm_toe_off(): after a seen start shorter than min_contact_s it was a
//   dip (no event); a landing's strike is reported before its toe-off.
bool LiveGaitDetector::on_belt(Contact c) {
  return c == Contact::kUnseenStart || c == Contact::kLanding || c == Contact::kSkimming ||
         c == Contact::kStance;
}

bool LiveGaitDetector::lifted(Contact c) {
  return c == Contact::kLiftedUnseen || c == Contact::kLiftedLanding || c == Contact::kLiftedStance;
}

void LiveGaitDetector::step_side(int side, const Smoothed& s) {
  SideState& st = sides_[side];
  const bool have_previous = st.contact != Contact::kNoHistory;
  const double clearance = std::min(heel_level_px_[side] - levelled(s.heel[side], s.heel_x[side]),
                                    ball_level_px_[side] - levelled(s.ball[side], s.ball_x[side]));
  // A Schmitt trigger: on the belt below the contact threshold, off it only
  // beyond the leave threshold.
  const bool was_on = on_belt(st.contact);
  const double limit = was_on ? leave_threshold_px_ : threshold_px_;
  const bool on = clearance < limit;
  const double facing = image_facing();
  const double speed =
      have_previous && s.frame > st.previous_frame
          ? facing * (s.middle_x[side] - st.previous_middle_x) / (s.frame - st.previous_frame)
          : kNaN;
  if (on && std::isfinite(speed)) belt_speeds_.push(-speed);
  if (have_previous) track_rise(st, clearance, s);
  if (!have_previous) {
    st.speed_count = 0;  // no speed history across a gap
    st.contact = on ? Contact::kUnseenStart : Contact::kSwing;
    st.risen = false;
    st.start_s = s.time_s;
  } else if (was_on != on) {
    double t = 0, f = 0;
    crossing(st.previous_clearance, st.previous_time_s, st.previous_frame, clearance, s.time_s,
             s.frame, limit, &t, &f);
    if (on)
      land(side, speed, s, t, f);
    else
      leave(st, clearance, t, f);
  }
  if (st.contact == Contact::kSkimming) time_skimming_strike(st, speed, s);
  st.previous_clearance = clearance;
  st.previous_time_s = s.time_s;
  st.previous_frame = s.frame;
  st.previous_middle_x = s.middle_x[side];
  st.previous_speed = speed;
  if (std::isfinite(speed)) {
    st.speeds[st.speed_next] = {s.time_s, s.frame, speed};
    st.speed_next = (st.speed_next + 1) % st.speeds.size();
    st.speed_count = std::min(st.speed_count + 1, st.speeds.size());
  }
  if (lifted(st.contact) && s.time_s - st.lift_s >= options_.min_swing_s) confirm_toe_off(side);
  // On the belt for min_contact_s: whatever follows, this contact is kept.
  if (st.contact == Contact::kLanding && s.time_s - st.start_s >= options_.min_contact_s) {
    st.contact = Contact::kStance;
    emit_strike(side, st.start_s, st.start_frame);
  }
}

// The last crossing of the toe-off threshold, and the time of its last rise.
void LiveGaitDetector::track_rise(SideState& st, double clearance, const Smoothed& s) {
  const double rise_level = toe_off_threshold_px_;
  if ((st.previous_clearance < rise_level) == (clearance < rise_level)) return;
  st.risen = clearance >= rise_level;
  if (!st.risen) return;
  crossing(st.previous_clearance, st.previous_time_s, st.previous_frame, clearance, s.time_s,
           s.frame, rise_level, &st.rise_s, &st.rise_frame);
  // A lift decided below this level is timed by this rise (as offline).
  if (lifted(st.contact) && !st.toe_off_from_rise && rise_level > leave_threshold_px_) {
    st.toe_off_from_rise = true;
    st.toe_off_s = st.rise_s;
    st.toe_off_frame = st.rise_frame;
  }
}

// The clearance rose through the leave threshold at (t, f): a lift, pending
// until min_swing_s says it was no noise inside the stance.
void LiveGaitDetector::leave(SideState& st, double clearance, double t, double f) {
  // A skimming foot never moved with the belt: the crossing times its strike.
  st.contact = st.contact == Contact::kUnseenStart ? Contact::kLiftedUnseen
               : st.contact == Contact::kStance    ? Contact::kLiftedStance
                                                   : Contact::kLiftedLanding;
  st.lift_s = t;
  st.lift_frame = f;
  // Timed where the clearance rose through the toe-off threshold: last
  // before this leave crossing, or (a higher threshold) first after it.
  const double rise_level = toe_off_threshold_px_;
  const bool timed_by_rise =
      st.risen && (rise_level <= leave_threshold_px_ || clearance >= rise_level);
  st.toe_off_from_rise = timed_by_rise;
  st.toe_off_s = timed_by_rise ? st.rise_s : t;
  st.toe_off_frame = timed_by_rise ? st.rise_frame : f;
}

// The clearance fell below the contact threshold at (t, f).
void LiveGaitDetector::land(int side, double speed, const Smoothed& s, double t, double f) {
  SideState& st = sides_[side];
  if (lifted(st.contact) && t - st.lift_s < options_.min_swing_s) {
    // Noise inside one stance: the contact goes on.
    st.contact = st.contact == Contact::kLiftedUnseen   ? Contact::kUnseenStart
                 : st.contact == Contact::kLiftedStance ? Contact::kStance
                                                        : Contact::kLanding;
    return;
  }
  if (lifted(st.contact)) confirm_toe_off(side);  // its swing ended between two samples
  st.start_s = t;
  st.start_frame = f;
  // The foot's speed at the crossing: still swinging forwards, it skims.
  const double u = s.time_s > st.previous_time_s
                       ? (t - st.previous_time_s) / (s.time_s - st.previous_time_s)
                       : 1.0;
  const double at_crossing = st.previous_speed + u * (speed - st.previous_speed);
  const bool skimming = options_.skimming_speed_per_belt_speed > 0 && belt_px_per_frame_ > 0 &&
                        at_crossing > options_.skimming_speed_per_belt_speed * belt_px_per_frame_;
  st.contact = skimming ? Contact::kSkimming : Contact::kLanding;
  if (!skimming) time_landed_strike(st, at_crossing);
}

// A foot landing already carried back at the landed speed: its strike where
// it took that speed, from the last samples' speeds, up to landed_lead_s
// before the crossing (the crossing stands beyond, or without a belt).
void LiveGaitDetector::time_landed_strike(SideState& st, double at_crossing) {
  const double level = -options_.landed_speed_per_belt_speed * belt_px_per_frame_;
  if (options_.landed_lead_s <= 0 || belt_px_per_frame_ <= 0 || !std::isfinite(at_crossing) ||
      at_crossing > level)
    return;
  double newer_t = st.start_s, newer_f = st.start_frame, newer_v = at_crossing;
  const std::size_t n = st.speeds.size();
  for (std::size_t back = 1; back <= st.speed_count; ++back) {
    const auto& older = st.speeds[(st.speed_next + n - back) % n];
    if (older.time_s >= newer_t) continue;  // the sample the crossing follows is newer
    if (st.start_s - older.time_s > options_.landed_lead_s) return;
    if (older.speed > level) {
      crossing(older.speed, older.time_s, older.frame, newer_v, newer_t, newer_f, level,
               &st.start_s, &st.start_frame);
      return;
    }
    newer_t = older.time_s;
    newer_f = older.frame;
    newer_v = older.speed;
  }
}

// A skimming foot lands where its backward speed reaches the landed speed
// (interpolated between this sample and the previous one).
void LiveGaitDetector::time_skimming_strike(SideState& st, double speed, const Smoothed& s) {
  if (!std::isfinite(speed) || !std::isfinite(st.previous_speed)) {
    st.contact = Contact::kLanding;  // no speed to judge by: the crossing stands
    return;
  }
  const double level = -options_.landed_speed_per_belt_speed * belt_px_per_frame_;
  if (speed > level) return;
  crossing(st.previous_speed, st.previous_time_s, st.previous_frame, speed, s.time_s, s.frame,
           level, &st.start_s, &st.start_frame);
  st.contact = Contact::kLanding;
}

void LiveGaitDetector::confirm_toe_off(int side) {
  SideState& st = sides_[side];
  const Contact lift = st.contact;
  st.contact = Contact::kSwing;
  if (lift != Contact::kLiftedUnseen) {
    if (st.lift_s - st.start_s < options_.min_contact_s) return;  // a swinging foot's dip
    if (lift == Contact::kLiftedLanding) emit_strike(side, st.start_s, st.start_frame);
  }
  emit_toe_off(side, st.toe_off_s, st.toe_off_frame);
}

void LiveGaitDetector::close_unseen(int side) {
  SideState& st = sides_[side];
  if (st.contact == Contact::kNoHistory) return;
  // A lift seen before the cut stands (its swing cannot be merged across it);
  // a contact cut before its end is not judged a dip (as offline).
  if (lifted(st.contact)) {
    confirm_toe_off(side);
  } else if (st.contact == Contact::kLanding || st.contact == Contact::kSkimming) {
    emit_strike(side, st.start_s, st.start_frame);
  }
  st.contact = Contact::kSwing;
}

void LiveGaitDetector::cut_contacts() {
  for (int side = 0; side < 2; ++side) {
    SideState& st = sides_[side];
    close_unseen(side);
    st.contact = Contact::kNoHistory;
    if (st.stride_start == StrideStart::kStrike) st.stride_start = StrideStart::kBeforeGap;
  }
}

double LiveGaitDetector::camera_roll_deg() const {
  const double slope = scene_slope_ && std::isfinite(*scene_slope_)
                           ? static_cast<double>(*scene_slope_)
                           : belt_slope_;
  return std::atan(slope) * kDegPerRad * image_facing();
}

double LiveGaitDetector::camera_roll_deg(const LiveGaitSample& current) const {
  const double roll = camera_roll_deg();
  if (toe_ahead_sum_px_ != 0 || !current.valid) return roll;
  const double ahead = current.feet[0].toe_ahead_x_px + current.feet[1].toe_ahead_x_px;
  return ahead < 0 ? -roll : roll;  // image_facing() said +1
}

void LiveGaitDetector::finish() {
  event_count_ = stride_count_ = 0;
  for (int side = 0; side < 2; ++side)
    close_unseen(side);
}

void LiveGaitDetector::emit(int side, GaitEventType type, double time_s, double frame) {
  if (event_count_ < events_.size())
    events_[event_count_++] = {static_cast<Side>(side), type, time_s, frame};
}

void LiveGaitDetector::emit_toe_off(int side, double time_s, double frame) {
  emit(side, GaitEventType::kToeOff, time_s, frame);
  SideState& st = sides_[side];
  if (st.stride_start != StrideStart::kNone && time_s > st.strike_s &&
      (std::isnan(st.first_toe_off_s) || time_s < st.first_toe_off_s))
    st.first_toe_off_s = time_s;
}

double LiveGaitDetector::median_recent_stride_s() {
  std::array<double, 9> sorted = recent_strides_s_;
  const auto end = sorted.begin() + static_cast<std::ptrdiff_t>(recent_stride_count_);
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(recent_stride_count_ / 2);
  std::nth_element(sorted.begin(), middle, end);
  return *middle;
}

void LiveGaitDetector::emit_strike(int side, double time_s, double frame) {
  emit(side, GaitEventType::kFootStrike, time_s, frame);
  SideState& st = sides_[side];
  const int other = 1 - side;
  // The stride this strike closes (the definition of strides_from_events).
  if (st.stride_start == StrideStart::kStrike && st.other_strikes_since_strike == 1 &&
      std::isfinite(st.first_toe_off_s) && std::isfinite(st.first_other_strike_s) &&
      st.first_toe_off_s < time_s && st.first_other_strike_s < time_s) {
    Stride s;
    s.side = static_cast<Side>(side);
    s.strike_s = st.strike_s;
    s.toe_off_s = st.first_toe_off_s;
    s.other_strike_s = st.first_other_strike_s;
    s.next_strike_s = time_s;
    s.stride_time_s = time_s - st.strike_s;
    s.contact_time_s = s.toe_off_s - s.strike_s;
    s.flight_time_s = std::max(0.0, s.other_strike_s - s.toe_off_s);
    s.step_time_s = s.other_strike_s - s.strike_s;
    if (options_.belt_speed_mps > 0) {
      s.stride_length_m = options_.belt_speed_mps * s.stride_time_s;
      s.step_length_m = options_.belt_speed_mps * s.step_time_s;
      s.stride_angle_deg = stride_angle_deg(s.flight_time_s, s.step_length_m);
    } else {
      s.stride_length_m = s.step_length_m = s.stride_angle_deg = kNaN;
    }
    const bool spans_gap = recent_stride_count_ >= 3 &&
                           s.stride_time_s > options_.max_stride_ratio * median_recent_stride_s();
    recent_strides_s_[recent_stride_next_] = s.stride_time_s;
    recent_stride_next_ = (recent_stride_next_ + 1) % recent_strides_s_.size();
    recent_stride_count_ = std::min(recent_stride_count_ + 1, recent_strides_s_.size());
    if (!spans_gap && stride_count_ < strides_.size()) strides_[stride_count_++] = s;
  }
  st.stride_start = StrideStart::kStrike;
  st.strike_s = time_s;
  st.first_toe_off_s = kNaN;
  st.first_other_strike_s = kNaN;
  st.other_strikes_since_strike = 0;
  SideState& o = sides_[other];
  ++o.other_strikes_since_strike;
  if (o.stride_start != StrideStart::kNone && time_s > o.strike_s &&
      (std::isnan(o.first_other_strike_s) || time_s < o.first_other_strike_s))
    o.first_other_strike_s = time_s;
}

}  // namespace stridecam
