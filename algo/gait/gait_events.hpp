// Foot strike and toe-off per side from the foot's clearance above the belt:
// a foot lands when its lowest sole point comes within a threshold of it, and
// leaves when it rises beyond that threshold plus a margin for noise. Times
// are interpolated between the frames where the clearance crosses them, so
// they are sub-frame. An event needs a tracked frame on both
// sides of its crossing: contacts cut by the clip's ends or a tracking gap
// give no invented event.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algo/body/body_angles.hpp"
#include "algo/core/status.hpp"
#include "algo/gait/gait_defaults.hpp"

namespace stridecam {

enum class GaitEventType : std::uint8_t { kFootStrike, kToeOff };

struct GaitEvent {
  Side side = kRight;
  GaitEventType type = GaitEventType::kFootStrike;
  double time_s = 0;  // sub-frame
  double frame = 0;   // time_s * fps, fractional
};

struct GaitEventOptions {
  double fps = 120;
  // Clearance (same unit as the series) below which the foot is on the belt.
  double contact_threshold = 0;
  // A contact lasts until the clearance exceeds this (the contact threshold
  // if lower): a margin above the threshold for the noise of the clearance, so
  // a stance foot that noise lifts for a moment stays on the belt.
  double leave_threshold = 0;
  // A toe-off is timed where the clearance rises through this (the leave
  // threshold if 0), before or after the leave crossing that decides it: the
  // leave threshold's noise margin would otherwise time it later the noisier
  // the clearance (late at 60 fps, early at 240).
  double toe_off_threshold = 0;
  // A constant shift of strikes/toe-offs, seconds, for a threshold crossing
  // that leads or lags the force-plate event (0 by default; nothing sets one).
  double foot_strike_offset_s = 0;
  double toe_off_offset_s = 0;
  double min_contact_s = kMinContactS;  // shorter dips are a swinging foot brushing the line
  double min_swing_s = kMinSwingS;      // shorter lifts are noise inside one stance
  // A foot on the belt moves backwards with it, so a strike is timed where the
  // foot takes on the belt's motion: where its speed towards the runner's
  // facing (series units per frame) falls through -landed_speed, the
  // crossing nearest the clearance's. After it, within the contact, for a foot
  // still faster than that at the clearance crossing (in late swing a tracked
  // heel a pixel low skims the belt); before it, within landed_lead_s, for a
  // foot already moving back with the belt (a tracked foot that sinks in
  // stance puts its level low and reaches it late). landed_speed 0 (or no
  // forward-speed series) keeps the clearance crossing.
  double landed_speed = 0;
  double landed_lead_s = 0;
};

// clearance[side][frame]: height of the foot's lowest point above the belt;
// NaN where the foot is untracked. forward_speed[side][frame] (optional, for
// landed_speed): the foot's speed towards the runner's facing, per frame.
// Events come out sorted by time.
Result<std::vector<GaitEvent>> detect_gait_events(std::span<const double> right_clearance,
                                                  std::span<const double> left_clearance,
                                                  const GaitEventOptions& options,
                                                  std::span<const double> right_forward_speed = {},
                                                  std::span<const double> left_forward_speed = {});

// Contact intervals [strike, toe-off] in fractional frames for one side,
// including those cut by the clip's ends (for belt-speed estimation).
struct ContactInterval {
  double start_frame = 0, end_frame = 0;      // strike, toe-off
  double lift_frame = 0;                      // the leave crossing, which judges dips and merges
  bool start_seen = false, end_seen = false;  // crossing observed, not cut off
};
std::vector<ContactInterval> find_contacts(std::span<const double> clearance,
                                           const GaitEventOptions& options,
                                           std::span<const double> forward_speed = {});

}  // namespace stridecam
