// Offline smoothing of one angle (or coordinate) series sampled once per
// frame, with gaps: one SmoothingSpline per track, where a track is a run of
// frames whose gaps of invalid frames are at most max_gap_s. Gaps inside a
// track are filled by the spline; frames outside every track stay invalid.
#pragma once

#include <cstdint>
#include <span>

#include "algo/core/status.hpp"

namespace stridecam {

struct SeriesSmoothingOptions {
  double fps = 120;
  double cutoff_hz = 12;  // the spline's half-gain frequency
  double max_gap_s = 0.1;
};

// values/valid per frame in; smoothed/smoothed_valid per frame out (same size).
Status smooth_series(std::span<const double> values, std::span<const std::uint8_t> valid,
                     const SeriesSmoothingOptions& options, std::span<double> smoothed,
                     std::span<std::uint8_t> smoothed_valid);

// Removes 360-degree jumps between consecutive valid samples in place.
void unwrap_degrees(std::span<double> values, std::span<const std::uint8_t> valid);

// An angle series (degrees) smoothed across the +-180 wrap: unwrapped (a copy),
// smoothed as smooth_series, and each result wrapped back to (-180, 180].
Status smooth_angle_series_deg(std::span<const double> values_deg,
                               std::span<const std::uint8_t> valid,
                               const SeriesSmoothingOptions& options,
                               std::span<double> smoothed_deg,
                               std::span<std::uint8_t> smoothed_valid);

}  // namespace stridecam
