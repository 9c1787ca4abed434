// Robust per-sample noise of a tracked coordinate: the MAD of its second
// differences, which a smooth trajectory keeps near zero (for white noise of
// sigma they are sigma * sqrt(6)). Shared by the offline analysis and the
// live gait detector.
#pragma once

#include <span>

namespace stridecam {

// |y[i] - 2 y[i-1] + y[i-2]| of consecutive tracked samples in, sigma out;
// reorders the span in place (no allocation); 0 when empty.
double noise_sigma_from_second_differences(std::span<double> abs_second_differences);

}  // namespace stridecam
