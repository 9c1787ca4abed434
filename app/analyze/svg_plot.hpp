// One inline-SVG plot of an angle over the gait cycle: mean line and a
// +-1 SD band per side, the toe-off of each side as a dashed line.
#pragma once

#include <string>

#include "algo/gait/cycle_curves.hpp"

namespace stridecam {

std::string cycle_plot_svg(const std::string& title, const CycleCurve& right,
                           const CycleCurve& left, double toe_off_right_percent,
                           double toe_off_left_percent);

}  // namespace stridecam
