// One inline-SVG plot of a joint angle over the whole session, per side,
// with the frames where the tracking is doubtful shaded: untracked frames
// grey, tracked frames whose fit quality is below `low_fit` orange; the
// fit itself as a thin trace in a strip beneath.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace stridecam {

struct TimelineInput {
  double fps = 0;
  std::span<const double> right_deg, left_deg;  // per frame, read where tracked
  std::span<const std::uint8_t> tracked;        // per frame: 1 = the runner tracked
  std::span<const float> fit;                   // per frame, [0, 1]
  float low_fit = 0;
};

std::string timeline_plot_svg(const std::string& title, const TimelineInput& in);

}  // namespace stridecam
