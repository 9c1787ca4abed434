// Causal twin of SmoothingSpline for the live stream: a Kalman filter on the
// cubic spline's own prior (twice-integrated white noise, Wahba 1978), with a
// Rauch-Tung-Striebel pass over the last `lag` samples after every new one.
// Its output for sample k - lag is E[f(t) | samples up to k]; as the lag grows
// it converges to the offline spline with the same lambda, and the latency is
// exactly lag / rate. Memory is fixed at compile time; push() never allocates.
//
// Invalid samples (an occluded or lost frame) are predicted through, which
// bridges short gaps with the same cubic the offline spline would draw.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>

#include "algo/core/status.hpp"

namespace stridecam {

struct FixedLagSmootherConfig {
  double sample_rate_hz = 120;
  double cutoff_hz = 12;     // half-gain frequency, as SmoothingSpline
  int lag_samples = 12;      // latency; at most FixedLagSmoother::kMaxLag
  int max_gap_samples = 24;  // longer runs of invalid samples end the track
};

struct SmoothedSample {
  bool valid = false;  // false while the lag fills and outside a track
  double value = 0;
};

class FixedLagSmoother {
 public:
  static constexpr int kMaxLag = 64;

  Status configure(const FixedLagSmootherConfig& config);
  void reset();

  // Adds the newest sample and returns the smoothed sample `lag` steps older.
  SmoothedSample push(bool valid, double value);
  int lag() const { return lag_; }

 private:
  struct Step {
    Eigen::Vector2d x_pred, x_filt;  // position, velocity
    Eigen::Matrix2d p_pred, p_filt;
    std::int64_t track = -1;       // which track the step belongs to, -1: none
    std::int64_t last_valid = -1;  // newest valid sample of that track up to here
  };
  Step& at(std::int64_t k) { return ring_[static_cast<std::size_t>(k % kRing)]; }

  static constexpr int kRing = kMaxLag + 1;
  std::array<Step, kRing> ring_{};
  Eigen::Matrix2d f_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d q_ = Eigen::Matrix2d::Zero();
  double r_ = 1;
  int lag_ = 0;
  int max_gap_ = 0;
  std::int64_t count_ = 0;  // samples pushed
  int gap_ = 0;             // consecutive invalid samples
  bool tracking_ = false;
  std::int64_t track_ = -1;       // current track
  std::int64_t last_valid_ = -1;  // newest valid sample of the current track
  bool configured_ = false;
};

}  // namespace stridecam
