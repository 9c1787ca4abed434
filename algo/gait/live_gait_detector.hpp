// Gait events and strides while the session runs, one frame at a time: the
// offline method of app/analyze (find_events + detect_gait_events +
// strides_from_events) made causal, in fixed memory.
//
//   * Foot points (heel and ball of each foot, image y down) are smoothed by a
//     centred binomial kernel (zero phase like the offline spline; half-gain
//     near kFootSmoothingCutoffHz), which delays them by `smoothing_delay_frames()`.
//   * Stance levels (heel, ball) are each foot's own belt line (find_belt_line's
//     deepest-fifth median; the far foot lands higher in the image) over the last
//     `level_window_s`; the contact threshold is max(0.05 foot length, 3 sigma
//     of the smoothed points' noise), sigma from the MAD of second differences;
//     the leave threshold is that plus 3 sigma more (kContactLeaveNoiseSigmas).
//     All are re-estimated every `statistics_period_s`; nothing is reported
//     before `warm_up_s` of tracked frames.
//   * The belt's slope in the image (a rolled camera, belt_slope.hpp) from the
//     level rings' samples; one search over its grid, on the samples of when
//     it began, is spread over kSlopeScanUpdates statistics updates, and the
//     rows are measured from a belt of the last slope found (level until the
//     first search ends).
//   * A foot lands when min(heel level - heel, ball level - ball) falls below
//     the contact threshold and stays on the belt until it rises beyond the
//     leave threshold (the offline Schmitt trigger); crossings are
//     interpolated in time (sub-frame).
//     The offline rules hold exactly: a lift shorter than min_swing_s inside a
//     stance is merged, a dip shorter than min_contact_s is no contact, an
//     invalid frame cuts a contact (no event is invented across it).
//   * A skimming foot (offline, GaitEventOptions::landed_speed): one that
//     crosses the contact threshold still moving forwards faster than
//     kSkimmingSpeedPerBeltSpeed of the belt's speed strikes where its
//     backward speed reaches kLandedSpeedPerBeltSpeed of it, within the
//     contact; one already moving back at the landed speed when it crosses
//     strikes where it took that speed, up to landed_lead_s before (as
//     offline). The belt's speed (pixels per frame) is the median backward
//     speed of the feet on the belt over the last level_window_s; the foot's
//     speed is the backward difference of its smoothed heel-toe midpoint.
//
// A stride (strides_from_events' definition) is dropped when it spans a
// tracking gap, holds two strikes of the other foot (one of its own was
// missed: the offline median rule cannot act before a few strides exist), or
// is longer than max_stride_ratio x the median of the last nine.
//
// Latency, bounded: a strike is reported min_contact_s after it (the dip
// rule needs that long; a skimming foot's, min_contact_s after it lands or
// when its contact ends), a toe-off min_swing_s after it (the merge rule),
// both plus the smoothing delay; a stride with its closing strike.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "algo/core/status.hpp"
#include "algo/gait/gait_defaults.hpp"
#include "algo/gait/gait_events.hpp"
#include "algo/gait/stride_parameters.hpp"

namespace stridecam {

// One foot in one frame, image pixels (y down).
struct FootPoints {
  double heel_y_px = 0;
  double ball_y_px = 0;       // ball_of_foot(heel, toe)
  double length_px = 0;       // heel to toe tip
  double middle_x_px = 0;     // the heel-toe midpoint: the foot's horizontal motion
  double toe_ahead_x_px = 0;  // toe x - heel x: which way the runner faces
  double heel_x_px = 0;       // the sole points' columns: the belt's slope (belt_slope.hpp);
  double ball_x_px = 0;       // 0 for both on every frame: the belt is taken as level
};
FootPoints foot_points(double heel_x_px, double heel_y_px, double toe_x_px, double toe_y_px);

struct LiveGaitSample {
  double time_s = 0;  // strictly increasing; frames may be missing (dropped)
  double frame = 0;   // the frame number, carried into the events (fractional)
  bool valid = false;
  std::array<FootPoints, 2> feet{};  // [kRight], [kLeft]
};

struct LiveGaitOptions {
  double fps = 120;
  double contact_threshold_per_foot_length = kContactThresholdPerFootLength;
  double contact_threshold_noise_sigmas = kContactThresholdNoiseSigmas;
  double contact_leave_noise_sigmas = kContactLeaveNoiseSigmas;
  double toe_off_clearance_per_foot_length = kToeOffClearancePerFootLength;
  double skimming_speed_per_belt_speed = kSkimmingSpeedPerBeltSpeed;  // 0: no skim rule
  double landed_speed_per_belt_speed = kLandedSpeedPerBeltSpeed;
  // A foot already carried back at the landed speed when it crosses the
  // threshold struck where it took that speed, up to this long before (0: off).
  double landed_lead_s = kLandedLeadS;
  double min_contact_s = kMinContactS;
  double min_swing_s = kMinSwingS;
  double level_window_s = 2.0;
  double warm_up_s = 1.0;
  double statistics_period_s = 0.25;
  double max_stride_ratio = 1.5;  // a stride this much longer than the recent median spans a gap
  double belt_speed_mps = 0;      // 0: unknown (lengths and the stride angle NaN)
};

class LiveGaitDetector {
 public:
  static constexpr std::size_t kMaxOutputs = 8;

  // Sizes every buffer; the only place the detector allocates.
  Status configure(const LiveGaitOptions& options);
  // A new session (no allocation).
  void reset();
  // One frame. The events and strides it confirmed are readable until the next call.
  void push(const LiveGaitSample& sample);
  // End of the session: a toe-off still waiting for its swing is confirmed.
  void finish();

  std::span<const GaitEvent> events() const { return {events_.data(), event_count_}; }
  std::span<const Stride> strides() const { return {strides_.data(), stride_count_}; }

  int smoothing_delay_frames() const { return taps_ / 2; }
  bool levels_ready() const { return levels_ready_; }
  double heel_level_px(int side) const { return heel_level_px_[side]; }
  double ball_level_px(int side) const { return ball_level_px_[side]; }
  double contact_threshold_px() const { return threshold_px_; }
  double leave_threshold_px() const { return leave_threshold_px_; }
  double toe_off_threshold_px() const { return toe_off_threshold_px_; }
  double belt_px_per_frame() const { return belt_px_per_frame_; }  // 0 until known
  double belt_slope() const { return belt_slope_; }                // dy/dx; 0 until a search ends
  // The camera's roll as level_segment_angles takes it: the scene's slope
  // (set_scene_slope) or else the belt's, in degrees, times the runner's
  // facing in the image (+1 right); 0 until one is known.
  double camera_roll_deg() const;
  // The same for a frame not pushed yet: before any frame has shown the
  // facing, `current`'s feet show it (the scene's slope is known from the
  // first frame, the facing the feet have summed only a smoothing window later).
  double camera_roll_deg(const LiveGaitSample& current) const;
  // The slope of the empty scene's lines along the belt (the segmenter's);
  // empty: the belt's slope from the feet gives the roll.
  void set_scene_slope(std::optional<float> slope) { scene_slope_ = slope; }

 private:
  struct Smoothed {
    double time_s = 0, frame = 0;
    bool valid = false;
    double heel[2] = {0, 0}, ball[2] = {0, 0}, middle_x[2] = {0, 0};
    double heel_x[2] = {0, 0}, ball_x[2] = {0, 0};
  };
  // One foot's contact, as states; the transitions are tabled in
  // live_gait_detector.cpp above step_side().
  enum class Contact : std::uint8_t {
    kNoHistory,      // no previous sample: the start, or after a gap
    kSwing,          // off the belt, no contact open
    kUnseenStart,    // on the belt since before its first sample: gives no strike
    kLanding,        // on the belt from a seen crossing, the strike not yet reported
    kSkimming,       // ... its strike waiting for the foot to move with the belt
    kStance,         // on the belt, the strike reported
    kLiftedUnseen,   // lifted for less than min_swing_s from kUnseenStart
    kLiftedLanding,  // ... from kLanding or kSkimming
    kLiftedStance,   // ... from kStance
  };
  // The strike that opens the stride the next strike closes.
  enum class StrideStart : std::uint8_t {
    kNone,
    kStrike,     // a strike, no tracking gap since
    kBeforeGap,  // a strike, then a tracking gap: the stride spans it
  };
  struct SideState {
    Contact contact = Contact::kNoHistory;
    double previous_clearance = 0, previous_time_s = 0, previous_frame = 0;
    double previous_middle_x = 0;         // the smoothed heel-toe midpoint
    double previous_speed = 0;            // forwards, px per frame (NaN: unknown)
    double start_s = 0, start_frame = 0;  // the open contact's strike
    double lift_s = 0, lift_frame = 0;    // the pending lift's leave crossing
    bool toe_off_from_rise = false;       // the pending lift's toe-off is a rise's, not the leave's
    double toe_off_s = 0, toe_off_frame = 0;
    // The last rise through the toe-off threshold (which times the toe-off).
    bool risen = false;
    double rise_s = 0, rise_frame = 0;
    // The last samples' speeds, newest at speeds[(speed_next + n - 1) % n]:
    // where a foot already moving with the belt at its landing took that speed.
    struct SpeedSample {
      double time_s = 0, frame = 0, speed = 0;
    };
    std::array<SpeedSample, 64> speeds{};  // 60 ms up to 1,000 fps
    std::size_t speed_count = 0, speed_next = 0;
    // The stride that the next strike closes.
    StrideStart stride_start = StrideStart::kNone;
    double strike_s = 0, first_toe_off_s = 0, first_other_strike_s = 0;
    int other_strikes_since_strike = 0;  // two: this foot's strike between was missed
  };
  class Ring {
   public:
    void allocate(std::size_t capacity) {
      values_.assign(capacity, 0.0);
      limit_ = capacity;
    }
    // Keep only the newest `limit` values (at most the capacity); clears.
    void limit_to(std::size_t limit) {
      limit_ = std::clamp<std::size_t>(limit, 1, values_.size());
      clear();
    }
    void clear() { next_ = count_ = 0; }
    void push(double v);
    std::size_t size() const { return count_; }
    std::span<const double> values() const { return {values_.data(), count_}; }

   private:
    std::vector<double> values_;
    std::size_t limit_ = 0, next_ = 0, count_ = 0;
  };

  void smooth_and_step(const LiveGaitSample& sample);
  void learn(const Smoothed& s);
  void update_statistics();
  void scan_belt_slope(double foot_length_px);
  // A sole point's row measured from the belt of the current slope.
  double levelled(double y, double x) const { return y - belt_slope_ * (x - belt_pivot_x_px_); }
  double image_facing() const { return toe_ahead_sum_px_ < 0 ? -1.0 : 1.0; }
  static bool on_belt(Contact c);
  static bool lifted(Contact c);
  void step_side(int side, const Smoothed& s);
  void track_rise(SideState& st, double clearance, const Smoothed& s);
  void leave(SideState& st, double clearance, double t, double f);
  void land(int side, double speed, const Smoothed& s, double t, double f);
  void time_skimming_strike(SideState& st, double speed, const Smoothed& s);
  void time_landed_strike(SideState& st, double at_crossing);
  void cut_contacts();
  void close_unseen(int side);
  void confirm_toe_off(int side);
  void emit_strike(int side, double time_s, double frame);
  void emit_toe_off(int side, double time_s, double frame);
  void emit(int side, GaitEventType type, double time_s, double frame);
  double median_recent_stride_s();

  LiveGaitOptions options_;
  bool configured_ = false;
  int taps_ = 1;
  std::array<double, 9> weights_{};
  double noise_gain_ = 1;  // sigma of the smoothed points per sigma of the raw ones
  std::array<LiveGaitSample, 9> window_{};
  int window_count_ = 0;
  LiveGaitSample last_raw_[2];  // the two previous raw samples (second differences)
  int raw_history_ = 0;

  Ring second_differences_[4];  // heel r, heel l, ball r, ball l
  Ring heel_levels_[2], ball_levels_[2], foot_lengths_, belt_speeds_;
  Ring heel_columns_[2], ball_columns_[2];  // beside the level rings, sample for sample
  std::vector<double> scratch_, slope_bins_;
  double belt_slope_ = 0, belt_pivot_x_px_ = 0;
  std::optional<float> scene_slope_;
  int slope_scan_next_ = 0;  // the next coarse slope of the search under way
  double slope_scan_best_ = 0, slope_scan_best_density_ = 0;
  // The samples the search under way scores every slope on (the level rings
  // when it began), so its slopes' densities compare: heel r, ball r, heel l, ball l.
  std::vector<double> scan_columns_[4], scan_rows_[4];
  std::size_t scan_samples_[4] = {};
  int level_decimation_ = 1, level_phase_ = 0;
  int statistics_period_frames_ = 1, frames_since_statistics_ = 0;
  std::int64_t tracked_frames_ = 0;
  int warm_up_frames_ = 1;
  bool levels_ready_ = false;
  double heel_level_px_[2] = {}, ball_level_px_[2] = {};
  double threshold_px_ = 0, leave_threshold_px_ = 0;
  double toe_off_threshold_px_ = 0;
  double belt_px_per_frame_ = 0;
  double toe_ahead_sum_px_ = 0;  // its sign: the runner's facing in the image

  SideState sides_[2];
  std::array<double, 9> recent_strides_s_{};
  std::size_t recent_stride_count_ = 0, recent_stride_next_ = 0;

  std::array<GaitEvent, kMaxOutputs> events_{};
  std::size_t event_count_ = 0;
  std::array<Stride, kMaxOutputs> strides_{};
  std::size_t stride_count_ = 0;
};

}  // namespace stridecam
