// report.html: one self-contained page (inline CSS and SVG, no scripts, no
// fonts, no network) with the parameter table beside published values for
// similar speeds and the segment and joint angles over the normalised gait
// cycle, mean +- SD per side (Ferryanto et al. 2022, Figures 6 and 7); and
// the knee angles over the whole session, the frames whose fit quality is
// below kLowFit (or that were not tracked) shaded.
#pragma once

#include <span>
#include <string>

#include "algo/gait/gait_analysis.hpp"
#include "algo/gait/tracked_frame.hpp"

namespace stridecam {

std::string format_report_html(const GaitAnalysis& analysis, const AnalysisScene& scene,
                               std::span<const TrackedFrame> frames);

}  // namespace stridecam
