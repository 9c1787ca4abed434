// A frame's fit quality in [0, 1]: how well the posed model and the
// silhouette agree, 1 where they agree everywhere. The geometric mean of two
// intersections over union, the whole body's and the legs' (the rows from
// the hips down): the body's alone counts the unmodelled arms as much as a
// lost leg, the legs' alone misses a trunk gone astray. On the dev set it
// follows the frame's angle error best of the measures tried
// (docs/design/tracking.md, "Fit quality").
#pragma once

#include "algo/track/pose_cost.hpp"

namespace stridecam {

float fit_quality(const Overlap& body, const Overlap& legs);

}  // namespace stridecam
