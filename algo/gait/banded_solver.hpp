// Symmetric positive-definite band matrix with an in-place LDL^T solve:
// O(n * bandwidth^2), no fill outside the band. The smoothing spline's system
// is pentadiagonal (bandwidth 2).
#pragma once

#include <Eigen/Core>

#include "algo/core/status.hpp"

namespace stridecam {

class BandedSpdMatrix {
 public:
  BandedSpdMatrix(Eigen::Index n, int bandwidth)
      : bands_(Eigen::MatrixXd::Zero(n, bandwidth + 1)) {}

  // Element (row, row - offset) of the lower triangle, offset 0..bandwidth.
  double& at(Eigen::Index row, int offset) { return bands_(row, offset); }

  // Replaces the contents by the LDL^T factors; fails if not positive definite.
  Status factorize();
  void solve_in_place(Eigen::VectorXd& b) const;

 private:
  Eigen::MatrixXd bands_;  // column 0: D, column k: L(row, row - k)
};

}  // namespace stridecam
