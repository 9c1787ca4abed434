#include "algo/track/fit_quality.hpp"

#include <cmath>

namespace stridecam {

float fit_quality(const Overlap& body, const Overlap& legs) {
  const float product = body.iou() * legs.iou();
  return product > 0 ? std::sqrt(product) : 0.0F;
}

}  // namespace stridecam
