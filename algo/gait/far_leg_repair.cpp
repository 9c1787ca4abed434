#include "algo/gait/far_leg_repair.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "algo/body/range_of_motion.hpp"

namespace stridecam {
namespace {

// Of the lags whose autocorrelation is within this share of the best, the
// shortest local peak is the stride (two strides correlate as well as one).
constexpr double kPeakShare = 0.9;

// Normalised autocorrelation of one thigh at `lag` over the valid pairs.
double autocorrelation(const std::vector<double>& x, std::span<const std::uint8_t> valid, int lag) {
  double xy = 0, xx = 0, yy = 0;
  for (std::size_t t = 0; t + static_cast<std::size_t>(lag) < x.size(); ++t) {
    const std::size_t u = t + static_cast<std::size_t>(lag);
    if (!valid[t] || !valid[u]) continue;
    xy += x[t] * x[u];
    xx += x[t] * x[t];
    yy += x[u] * x[u];
  }
  return xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0.0;
}

// The side's thigh angles about their mean over the valid frames.
std::vector<double> centred_thigh(std::span<const SegmentAngles> angles,
                                  std::span<const std::uint8_t> valid, int side) {
  std::vector<double> x(angles.size(), 0.0);
  double sum = 0;
  int n = 0;
  for (std::size_t t = 0; t < angles.size(); ++t) {
    if (!valid[t]) continue;
    x[t] = angles[t].thigh_deg[side];
    sum += x[t];
    ++n;
  }
  const double mean = n > 0 ? sum / n : 0.0;
  for (std::size_t t = 0; t < angles.size(); ++t)
    if (valid[t]) x[t] -= mean;
  return x;
}

}  // namespace

int repair_far_leg_frame(SegmentAngles& now, const LegAngles& a, const LegAngles& b, Side near_side,
                         const FarLegRepairConfig& config) {
  const int far = 1 - near_side;
  const SegmentAngles as_tracked = now;
  int changed = 0;
  const auto repair = [&](float(&segment)[2], float from_a, float from_b) {
    const float disagreement = wrap_deg(from_b - from_a);
    if (std::fabs(disagreement) > config.max_disagreement_deg) return;
    const float predicted = wrap_deg(from_a + 0.5F * disagreement);
    if (std::fabs(wrap_deg(segment[far] - predicted)) <= config.max_deviation_deg) return;
    segment[far] = predicted;
    ++changed;
  };
  repair(now.thigh_deg, a.thigh_deg, b.thigh_deg);
  repair(now.shank_deg, a.shank_deg, b.shank_deg);
  repair(now.foot_deg, a.foot_deg, b.foot_deg);
  // A far leg joined from two sources must still be a possible pose.
  if (changed > 0 && !within_range_of_motion(joint_angles_from(now), RangeOfMotion{})) {
    now = as_tracked;
    return 0;
  }
  return changed;
}

std::optional<int> stride_period_frames(std::span<const SegmentAngles> angles,
                                        std::span<const std::uint8_t> valid, double fps,
                                        const FarLegRepairConfig& config) {
  if (valid.size() != angles.size() || !(fps > 0)) return std::nullopt;
  const int lo = std::max(2, static_cast<int>(std::lround(config.min_period_s * fps)));
  const int hi = static_cast<int>(std::lround(config.max_period_s * fps));
  if (static_cast<std::size_t>(2 * lo) >= angles.size() || hi <= lo) return std::nullopt;
  const std::vector<double> right = centred_thigh(angles, valid, kRight);
  const std::vector<double> left = centred_thigh(angles, valid, kLeft);
  // One lag beyond each end, so that a peak at either end can be told.
  std::vector<double> r(static_cast<std::size_t>(hi - lo + 3), 0.0);
  for (int lag = lo - 1; lag <= hi + 1; ++lag) {
    if (static_cast<std::size_t>(lag) >= angles.size()) break;
    r[static_cast<std::size_t>(lag - lo + 1)] =
        0.5 * (autocorrelation(right, valid, lag) + autocorrelation(left, valid, lag));
  }
  const double best = *std::max_element(r.begin() + 1, r.end() - 1);
  if (best < config.min_periodicity) return std::nullopt;
  for (std::size_t k = 1; k + 1 < r.size(); ++k) {
    if (r[k] < kPeakShare * best || r[k] < r[k - 1] || r[k] < r[k + 1]) continue;
    // A stride, not a drift: half a stride later each thigh swings the other
    // way (a slowly wandering series correlates with itself at every lag).
    const int period = lo + static_cast<int>(k) - 1;
    const int half = (period + 1) / 2;
    if (autocorrelation(right, valid, half) + autocorrelation(left, valid, half) > 0)
      return std::nullopt;
    return period;
  }
  return std::nullopt;
}

Result<FarLegRepair> repair_far_leg(std::span<SegmentAngles> angles,
                                    std::span<const std::uint8_t> valid, Side near_side, double fps,
                                    const FarLegRepairConfig& config,
                                    std::span<std::uint8_t> repaired) {
  if (valid.size() != angles.size() || (!repaired.empty() && repaired.size() != angles.size()))
    return Status::error(StatusCode::kInvalidArgument,
                         "far leg repair: %zu frames of angles, %zu valid flags, %zu marks",
                         angles.size(), valid.size(), repaired.size());
  std::fill(repaired.begin(), repaired.end(), std::uint8_t{0});
  FarLegRepair out;
  const std::optional<int> period = stride_period_frames(angles, valid, fps, config);
  if (!period) return out;
  out.period_frames = *period;
  const auto half = static_cast<std::ptrdiff_t>((*period + 1) / 2);
  const auto n = static_cast<std::ptrdiff_t>(angles.size());
  const auto tracked_at = [&](std::ptrdiff_t t) {
    return t >= 0 && t < n && valid[static_cast<std::size_t>(t)] != 0;
  };
  const auto stride = static_cast<std::ptrdiff_t>(*period);
  for (std::ptrdiff_t t = 0; t < n; ++t) {
    if (!tracked_at(t)) continue;
    // The near leg at the far one's phase, twice a stride apart: half a
    // stride before and after; where one of those was not tracked (the
    // clip's first and last half stride, a gap), both after or both before.
    std::ptrdiff_t first = t - half, second = t + half;
    if (!tracked_at(first) || !tracked_at(second)) {
      if (tracked_at(t + half) && tracked_at(t + half + stride)) {
        first = t + half;
        second = t + half + stride;
      } else if (tracked_at(t - half - stride) && tracked_at(t - half)) {
        first = t - half - stride;
        second = t - half;
      } else {
        continue;
      }
    }
    const int changed = repair_far_leg_frame(
        angles[static_cast<std::size_t>(t)],
        // Only far segments change, so the near leg read here is as tracked.
        leg_angles_of(angles[static_cast<std::size_t>(first)], near_side),
        leg_angles_of(angles[static_cast<std::size_t>(second)], near_side), near_side, config);
    if (changed == 0) continue;
    out.repaired_segments += changed;
    ++out.repaired_frames;
    if (!repaired.empty()) repaired[static_cast<std::size_t>(t)] = 1;
  }
  return out;
}

}  // namespace stridecam
