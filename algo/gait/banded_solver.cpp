#include "algo/gait/banded_solver.hpp"

#include <algorithm>

namespace stridecam {

Status BandedSpdMatrix::factorize() {
  const Eigen::Index n = bands_.rows();
  const auto w = static_cast<int>(bands_.cols()) - 1;
  for (Eigen::Index i = 0; i < n; ++i) {
    // L(i, j) for j = i - w .. i - 1, then D(i).
    for (auto k = static_cast<int>(std::min<Eigen::Index>(w, i)); k >= 1; --k) {
      const Eigen::Index j = i - k;
      double s = bands_(i, k);
      for (int m = 1; k + m <= w && m <= j; ++m) {
        // sum over p = j - m: L(i, p) D(p) L(j, p)
        s -= bands_(i, k + m) * bands_(j - m, 0) * bands_(j, m);
      }
      bands_(i, k) = s / bands_(j, 0);
    }
    double d = bands_(i, 0);
    for (int k = 1; k <= std::min<Eigen::Index>(w, i); ++k)
      d -= bands_(i, k) * bands_(i, k) * bands_(i - k, 0);
    if (!(d > 0)) {
      return Status::error(StatusCode::kInternal, "band matrix is not positive definite");
    }
    bands_(i, 0) = d;
  }
  return Status::ok();
}

void BandedSpdMatrix::solve_in_place(Eigen::VectorXd& b) const {
  const Eigen::Index n = bands_.rows();
  const auto w = static_cast<int>(bands_.cols()) - 1;
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = 1; k <= std::min<Eigen::Index>(w, i); ++k)
      b[i] -= bands_(i, k) * b[i - k];
  for (Eigen::Index i = 0; i < n; ++i)
    b[i] /= bands_(i, 0);
  for (Eigen::Index i = n - 1; i >= 0; --i)
    for (int k = 1; k <= w && i + k < n; ++k)
      b[i] -= bands_(i + k, k) * b[i + k];
}

}  // namespace stridecam
