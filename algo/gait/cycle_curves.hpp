// Angles over the normalised gait cycle (0-100 % from a foot strike to the
// next strike of the same foot), mean and SD over strides, per side: the
// curves of the paper's Figures 6 (segments) and 7 (joints).
#pragma once

#include <array>

#include "algo/gait/gait_analysis.hpp"

namespace stridecam {

enum CycleChannel : int {
  kCycTrunk,
  kCycPelvis,
  kCycThigh,
  kCycShank,
  kCycFoot,
  kCycHip,
  kCycKnee,
  kCycAnkle,
  kCycleChannels
};
const char* cycle_channel_name(CycleChannel c);  // "trunk", ..., "ankle"

inline constexpr int kCyclePoints = 101;

struct CycleCurve {
  std::array<double, kCyclePoints> mean{}, sd{};
  int strides = 0;  // strides whose every frame was tracked
};

struct CycleCurves {
  CycleCurve curve[2][kCycleChannels];  // [side][channel]
  double toe_off_percent[2] = {0, 0};   // mean contact / stride time
};

CycleCurves cycle_curves(const GaitAnalysis& analysis);

}  // namespace stridecam
