#include "algo/gait/series_smoother.hpp"

#include <cmath>
#include <vector>

#include "algo/body/angle_wrap.hpp"
#include "algo/gait/smoothing_spline.hpp"

namespace stridecam {

Status smooth_series(std::span<const double> values, std::span<const std::uint8_t> valid,
                     const SeriesSmoothingOptions& options, std::span<double> smoothed,
                     std::span<std::uint8_t> smoothed_valid) {
  const std::size_t n = values.size();
  if (valid.size() != n || smoothed.size() != n || smoothed_valid.size() != n ||
      !(options.fps > 0) || !(options.cutoff_hz > 0)) {
    return Status::error(StatusCode::kInvalidArgument, "series smoothing: mismatched inputs");
  }
  const double h = 1.0 / options.fps;
  const double lambda = spline_lambda_for_cutoff(options.cutoff_hz, h);
  const auto max_gap_frames = static_cast<std::size_t>(std::floor(options.max_gap_s * options.fps));
  for (std::size_t i = 0; i < n; ++i) {
    smoothed[i] = 0;
    smoothed_valid[i] = 0;
  }
  std::vector<double> t, y;
  SmoothingSpline spline;
  std::size_t i = 0;
  while (i < n) {
    while (i < n && !valid[i])
      ++i;
    if (i == n) break;
    // One track: from the valid frame i to the last valid frame before a long gap.
    t.clear();
    y.clear();
    const std::size_t first = i;
    std::size_t last = i;
    for (std::size_t j = i; j < n; ++j) {
      if (valid[j]) {
        t.push_back(static_cast<double>(j) * h);
        y.push_back(values[j]);
        last = j;
      } else if (j - last > max_gap_frames) {
        break;
      }
    }
    STRIDECAM_RETURN_IF_ERROR(spline.fit(t, y, lambda));
    for (std::size_t j = first; j <= last; ++j) {
      smoothed[j] = spline(static_cast<double>(j) * h);
      smoothed_valid[j] = 1;
    }
    i = last + 1;
  }
  return Status::ok();
}

void unwrap_degrees(std::span<double> values, std::span<const std::uint8_t> valid) {
  bool have_previous = false;
  double previous = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!valid[i]) continue;
    if (have_previous) {
      while (values[i] - previous > 180.0)
        values[i] -= 360.0;
      while (values[i] - previous < -180.0)
        values[i] += 360.0;
    }
    previous = values[i];
    have_previous = true;
  }
}

Status smooth_angle_series_deg(std::span<const double> values_deg,
                               std::span<const std::uint8_t> valid,
                               const SeriesSmoothingOptions& options,
                               std::span<double> smoothed_deg,
                               std::span<std::uint8_t> smoothed_valid) {
  if (valid.size() != values_deg.size()) {
    return Status::error(StatusCode::kInvalidArgument, "series smoothing: mismatched inputs");
  }
  std::vector<double> unwrapped(values_deg.begin(), values_deg.end());
  unwrap_degrees(unwrapped, valid);
  STRIDECAM_RETURN_IF_ERROR(smooth_series(unwrapped, valid, options, smoothed_deg, smoothed_valid));
  for (double& v : smoothed_deg)
    v = wrap_deg(v);
  return Status::ok();
}

}  // namespace stridecam
