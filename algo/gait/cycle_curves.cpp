#include "algo/gait/cycle_curves.hpp"

#include <cmath>
#include <vector>

namespace stridecam {
namespace {

double value_of(const SegmentAngles& s, Side side, int c) {
  const JointAngles j = joint_angles_from(s);
  switch (c) {
    case kCycTrunk:
      return s.trunk_deg;
    case kCycPelvis:
      return s.pelvis_deg;
    case kCycThigh:
      return s.thigh_deg[side];
    case kCycShank:
      return s.shank_deg[side];
    case kCycFoot:
      return s.foot_deg[side];
    case kCycHip:
      return j.hip_deg[side];
    case kCycKnee:
      return j.knee_deg[side];
    default:
      return j.ankle_deg[side];
  }
}

}  // namespace

const char* cycle_channel_name(CycleChannel c) {
  static const char* const kNames[] = {"trunk", "pelvis", "thigh", "shank",
                                       "foot",  "hip",    "knee",  "ankle"};
  return kNames[c];
}

CycleCurves cycle_curves(const GaitAnalysis& a) {
  CycleCurves out;
  for (int side = 0; side < 2; ++side) {
    std::vector<std::array<double, kCyclePoints>> samples[kCycleChannels];
    for (const Stride& s : a.strides) {
      if (s.side != side) continue;
      const double f0 = s.strike_s * a.fps, f1 = s.next_strike_s * a.fps;
      const auto first = static_cast<std::int64_t>(std::floor(f0));
      const auto last = static_cast<std::int64_t>(std::ceil(f1));
      if (first < 0 || last >= a.frames) continue;
      bool tracked = true;
      for (std::int64_t f = first; f <= last; ++f)
        tracked = tracked && a.angles_valid[static_cast<std::size_t>(f)];
      if (!tracked) continue;
      for (int c = 0; c < kCycleChannels; ++c) {
        std::array<double, kCyclePoints> curve{};
        for (int p = 0; p < kCyclePoints; ++p) {
          const double f = f0 + (f1 - f0) * p / (kCyclePoints - 1);
          const auto i = static_cast<std::size_t>(std::floor(f));
          const double u = f - static_cast<double>(i);
          const double v0 = value_of(a.angles[i], static_cast<Side>(side), c);
          const double v1 =
              value_of(a.angles[std::min(i + 1, a.angles.size() - 1)], static_cast<Side>(side), c);
          curve[static_cast<std::size_t>(p)] = v0 + u * (v1 - v0);
        }
        samples[c].push_back(curve);
      }
    }
    for (int c = 0; c < kCycleChannels; ++c) {
      CycleCurve& cc = out.curve[side][c];
      cc.strides = static_cast<int>(samples[c].size());
      for (std::size_t p = 0; p < kCyclePoints; ++p) {
        double sum = 0, ss = 0;
        for (const auto& s : samples[c])
          sum += s[p];
        const double n = static_cast<double>(samples[c].size());
        cc.mean[p] = n > 0 ? sum / n : NAN;
        for (const auto& s : samples[c])
          ss += (s[p] - cc.mean[p]) * (s[p] - cc.mean[p]);
        cc.sd[p] = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
      }
    }
    out.toe_off_percent[side] = 100.0 * a.side[side].duty_factor.mean;
  }
  return out;
}

}  // namespace stridecam
