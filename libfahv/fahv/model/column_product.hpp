// Matrix-vector products for the fixed-size matrices of the run-time loop.
#pragma once

#include <Eigen/Core>

namespace fahv::model {

/// A x for the fixed-size matrices of the run-time loop (Am, Bm, B, M, G),
/// summed column by column with fixed-size vector arithmetic. Eigen's A * x
/// calls its general matrix-vector kernel at these sizes, about twice as slow;
/// this runs once or more per lockstep step (bench_inprocess measures it).
template <typename MatrixT, typename VectorT>
Eigen::Matrix<double, MatrixT::RowsAtCompileTime, 1> column_product(
    const Eigen::MatrixBase<MatrixT>& A, const Eigen::MatrixBase<VectorT>& x) {
  static_assert(MatrixT::RowsAtCompileTime > 0 && MatrixT::ColsAtCompileTime > 0,
                "column_product is for fixed-size matrices");
  static_assert(static_cast<int>(VectorT::RowsAtCompileTime) ==
                static_cast<int>(MatrixT::ColsAtCompileTime));
  Eigen::Matrix<double, MatrixT::RowsAtCompileTime, 1> y = A.col(0) * x(0);
  for (int j = 1; j < MatrixT::ColsAtCompileTime; ++j) y += A.col(j) * x(j);
  return y;
}

}  // namespace fahv::model
