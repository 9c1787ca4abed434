#include "algo/gait/stride_totals.hpp"

#include "algo/core/math_constants.hpp"

namespace stridecam {

void StrideTotals::add(const Stride& s) {
  Sums& sums = sums_[s.side];
  ++sums.n;
  sums.stride_s += s.stride_time_s;
  sums.contact_s += s.contact_time_s;
  sums.flight_s += s.flight_time_s;
}

StrideMeans StrideTotals::means(std::optional<Side> side) const {
  Sums total;
  for (int s = 0; s < 2; ++s) {
    if (side && *side != s) continue;
    total.n += sums_[s].n;
    total.stride_s += sums_[s].stride_s;
    total.contact_s += sums_[s].contact_s;
    total.flight_s += sums_[s].flight_s;
  }
  StrideMeans m;
  m.strides = total.n;
  if (total.n == 0) {
    m.stride_time_s = m.stride_frequency_hz = m.cadence_spm = kNaN;
    m.contact_time_s = m.flight_time_s = m.duty_factor = kNaN;
    return m;
  }
  m.stride_time_s = total.stride_s / total.n;
  m.contact_time_s = total.contact_s / total.n;
  m.flight_time_s = total.flight_s / total.n;
  m.stride_frequency_hz = 1.0 / m.stride_time_s;
  m.cadence_spm = 120.0 / m.stride_time_s;
  m.duty_factor = m.contact_time_s / m.stride_time_s;
  return m;
}

}  // namespace stridecam
