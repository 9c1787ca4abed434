#include "tests/bench/analysis_bench_live.hpp"

#include "algo/gait/live_gait_detector.hpp"

namespace stridecam::bench {
namespace {

constexpr double kMatchToleranceS = 0.06;  // as the offline score
// A contact under way when the levels arrive gives no strike: score from a
// step later.
constexpr double kSettleS = 0.5;

LiveGaitSample sample_from(const TrackedFrame& f, std::size_t index, double fps) {
  LiveGaitSample s;
  s.time_s = static_cast<double>(index) / fps;
  s.frame = static_cast<double>(index);
  s.valid = f.valid;
  if (!f.valid) return s;
  const Joint heels[2] = {Joint::kRightHeel, Joint::kLeftHeel};
  const Joint toes[2] = {Joint::kRightToe, Joint::kLeftToe};
  for (int side = 0; side < 2; ++side) {
    const PixelPoint& heel = f.joint(heels[side]);
    const PixelPoint& toe = f.joint(toes[side]);
    s.feet[side] = foot_points(heel.x, heel.y, toe.x, toe.y);
  }
  return s;
}

std::vector<GaitEvent> of_type(const std::vector<GaitEvent>& events, GaitEventType type) {
  std::vector<GaitEvent> out;
  for (const GaitEvent& e : events)
    if (e.type == type) out.push_back(e);
  return out;
}

}  // namespace

LiveEventsScore score_live_events(const std::vector<TrackedFrame>& tracked, double fps,
                                  const std::vector<GaitEvent>& truth, double clip_s) {
  LiveGaitDetector live;
  LiveGaitOptions options;
  options.fps = fps;
  LiveEventsScore score;
  if (!live.configure(options).is_ok()) return score;
  std::vector<GaitEvent> found;
  bool ready = false;
  for (std::size_t i = 0; i < tracked.size(); ++i) {
    live.push(sample_from(tracked[i], i, fps));
    if (!ready && live.levels_ready()) {
      ready = true;
      // The levels are ready for the sample the smoothing delay behind this one.
      const double delay = live.smoothing_delay_frames();
      score.from_s = (static_cast<double>(i) - delay) / fps + kSettleS;
    }
    found.insert(found.end(), live.events().begin(), live.events().end());
  }
  live.finish();
  found.insert(found.end(), live.events().begin(), live.events().end());
  if (!ready) score.from_s = clip_s;
  score.all = testing::match_events(truth, found, kMatchToleranceS, score.from_s, clip_s);
  score.strikes = testing::match_events(of_type(truth, GaitEventType::kFootStrike),
                                        of_type(found, GaitEventType::kFootStrike),
                                        kMatchToleranceS, score.from_s, clip_s);
  score.toe_offs = testing::match_events(of_type(truth, GaitEventType::kToeOff),
                                         of_type(found, GaitEventType::kToeOff), kMatchToleranceS,
                                         score.from_s, clip_s);
  return score;
}

}  // namespace stridecam::bench
