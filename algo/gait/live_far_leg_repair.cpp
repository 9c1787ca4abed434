#include "algo/gait/live_far_leg_repair.hpp"

#include <algorithm>
#include <cmath>

#include "algo/body/range_of_motion.hpp"

namespace stridecam {

Status LiveFarLegRepair::configure(double fps, const FarLegRepairConfig& config) {
  if (!(fps > 0) || !(config.max_period_s > config.min_period_s) || !(config.min_period_s > 0))
    return Status::error(StatusCode::kInvalidArgument, "far leg repair: bad frame rate or periods");
  fps_ = fps;
  config_ = config;
  // Half a stride and one more of the longest stride, and this frame.
  const auto longest = static_cast<std::size_t>(std::ceil(config.max_period_s * fps));
  ring_.assign(longest + longest / 2 + 2, NearLeg{});
  reset();
  return Status::ok();
}

void LiveFarLegRepair::reset() {
  std::fill(ring_.begin(), ring_.end(), NearLeg{});
  next_ = 0;
  pushed_ = 0;
  stride_count_ = 0;
  period_frames_ = 0;
}

void LiveFarLegRepair::add_stride(double stride_time_s) {
  if (!(stride_time_s >= config_.min_period_s && stride_time_s <= config_.max_period_s)) return;
  strides_s_[static_cast<std::size_t>(stride_count_ % 3)] = stride_time_s;
  ++stride_count_;
  update_period();
}

void LiveFarLegRepair::update_period() {
  const double a = strides_s_[0], b = strides_s_[1], c = strides_s_[2];
  const double median = stride_count_ == 1 ? a
                        : stride_count_ == 2
                            ? 0.5 * (a + b)
                            : std::max(std::min(a, b), std::min(std::max(a, b), c));
  period_frames_ = static_cast<int>(std::lround(median * fps_));
}

const LiveFarLegRepair::NearLeg& LiveFarLegRepair::back(int frames) const {
  const std::size_t size = ring_.size();
  return ring_[(next_ + size - static_cast<std::size_t>(frames) % size) % size];
}

bool LiveFarLegRepair::push(SegmentAngles& angles, bool valid, Side near_side) {
  if (ring_.empty()) return false;
  const int near = near_side, far = 1 - near;
  bool changed = false;
  const int half = (period_frames_ + 1) / 2;
  if (valid && period_frames_ > 0 && pushed_ >= half + period_frames_) {
    const NearLeg& a = back(half);
    const NearLeg& b = back(half + period_frames_);
    if (a.valid && b.valid) {
      const SegmentAngles as_tracked = angles;
      const auto repair = [&](float(&segment)[2], float from_a, float from_b) {
        const float disagreement = wrap_deg(from_b - from_a);
        if (std::fabs(disagreement) > config_.max_disagreement_deg) return;
        const float predicted = wrap_deg(from_a + 0.5F * disagreement);
        if (std::fabs(wrap_deg(segment[far] - predicted)) <= config_.max_deviation_deg) return;
        segment[far] = predicted;
        changed = true;
      };
      repair(angles.thigh_deg, a.thigh, b.thigh);
      repair(angles.shank_deg, a.shank, b.shank);
      repair(angles.foot_deg, a.foot, b.foot);
      if (changed && !within_range_of_motion(joint_angles_from(angles), RangeOfMotion{})) {
        angles = as_tracked;
        changed = false;
      }
    }
  }
  NearLeg& slot = ring_[next_];
  slot.valid = valid;
  slot.thigh = angles.thigh_deg[near];
  slot.shank = angles.shank_deg[near];
  slot.foot = angles.foot_deg[near];
  next_ = (next_ + 1) % ring_.size();
  ++pushed_;
  return changed;
}

}  // namespace stridecam
