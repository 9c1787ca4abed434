#include "algo/gait/live_far_leg_repair.hpp"

#include <algorithm>
#include <cmath>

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
  bool changed = false;
  const int half = (period_frames_ + 1) / 2;
  if (valid && period_frames_ > 0 && pushed_ >= half + period_frames_) {
    const NearLeg& a = back(half);
    const NearLeg& b = back(half + period_frames_);
    if (a.valid && b.valid)
      changed = repair_far_leg_frame(angles, a.angles, b.angles, near_side, config_) > 0;
  }
  ring_[next_] = {valid, leg_angles_of(angles, near_side)};
  next_ = (next_ + 1) % ring_.size();
  ++pushed_;
  return changed;
}

}  // namespace stridecam
