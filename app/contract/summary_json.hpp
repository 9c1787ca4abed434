// summary.json of the contract as analyze writes it: SI units, means over all
// complete strides, each parameter also with its SD (`<key>_sd`), per side
// under "per_side". "per_stride" lists every complete stride. An unknown value
// is null, never a guess.
#pragma once

#include <string>

#include "algo/gait/gait_analysis.hpp"

namespace stridecam::contract {

std::string format_summary_json(const GaitAnalysis& analysis);

}  // namespace stridecam::contract
