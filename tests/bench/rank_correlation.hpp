// Spearman's rank correlation: Pearson's r of the two series' ranks, tied
// values sharing their mean rank. For the benchmarks' "does this figure
// follow that error" questions.
#pragma once

#include <span>

namespace stridecam::bench {

// 0 for fewer than two pairs or a constant series; a and b are paired by index.
double spearman_rho(std::span<const float> a, std::span<const float> b);

}  // namespace stridecam::bench
