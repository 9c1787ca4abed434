// The device's live gait detector on the same tracked frames as the offline
// analysis: what a phone shows during the session, scored against the
// force-plate events once the detector has warmed up.
#pragma once

#include <vector>

#include "algo/gait/gait_events.hpp"
#include "algo/gait/tracked_frame.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"

namespace stridecam::bench {

struct LiveEventsScore {
  double from_s = 0;  // events from here on are scored (the detector's first levels)
  testing::EventMatch all, strikes, toe_offs;
};

// Frames in order at `fps`; `truth` sorted by time; the clip lasts `clip_s`.
LiveEventsScore score_live_events(const std::vector<TrackedFrame>& tracked, double fps,
                                  const std::vector<GaitEvent>& truth, double clip_s);

}  // namespace stridecam::bench
