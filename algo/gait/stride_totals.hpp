// Running means of a live session's strides, per side and over both, in fixed
// memory (a session may hold thousands). Same definitions as
// summarize_strides: frequency and cadence from the mean stride time, duty
// factor = mean contact / mean stride time.
#pragma once

#include <optional>

#include "algo/gait/stride_parameters.hpp"

namespace stridecam {

struct StrideMeans {
  int strides = 0;
  // NaN when there is no stride.
  double stride_time_s = 0, stride_frequency_hz = 0, cadence_spm = 0, contact_time_s = 0,
         flight_time_s = 0, duty_factor = 0;
};

class StrideTotals {
 public:
  void clear() { *this = StrideTotals{}; }
  void add(const Stride& stride);
  // Over the strides of `side` (both sides when empty).
  StrideMeans means(std::optional<Side> side) const;

 private:
  struct Sums {
    int n = 0;
    double stride_s = 0, contact_s = 0, flight_s = 0;
  };
  Sums sums_[2];
};

}  // namespace stridecam
