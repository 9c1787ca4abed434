// One camera frame's angles as the pipeline hands them to the link, and their
// fixed-point wire form.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "algo/body/body_model.hpp"
#include "app/protocol/packet_codec.hpp"

namespace stridecam::protocol {

// The wire's segment order (stridecam_link.proto) is BodySegment's: a
// segment's angle travels at index_of(segment).
static_assert(kSegmentCount == kBodySegmentCount);

struct FrameSample {
  std::uint32_t frame = 0;
  std::uint64_t sensor_time_us = 0;                // from session start
  bool valid = false;                              // angles are ignored when false
  std::array<float, kSegmentCount> segment_deg{};  // indexed by index_of(BodySegment)
  float fit = 0;                                   // fit quality in [0, 1]; ignored when invalid
};

// Fit quality [0, 1] to the wire's percent, rounded and clamped (one varint byte).
inline std::uint8_t to_fit_percent(float fit) {
  if (!(fit > 0)) return 0;  // NaN too
  if (fit >= 1) return kMaxFitPercent;
  return static_cast<std::uint8_t>(std::lround(static_cast<double>(fit) * 100.0));
}

// Degrees to centidegrees, wrapped into (-180, 180] as the contract states.
inline std::int32_t to_centidegrees(float deg) {
  auto cdeg = static_cast<std::int64_t>(std::lround(static_cast<double>(deg) * 100.0));
  cdeg %= 36000;
  if (cdeg <= -kMaxAbsAngleCdeg) cdeg += 36000;
  if (cdeg > kMaxAbsAngleCdeg) cdeg -= 36000;
  return static_cast<std::int32_t>(cdeg);
}

}  // namespace stridecam::protocol
