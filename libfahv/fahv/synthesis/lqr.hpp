// Continuous-time LQR by SLICOT SB02OD (generalized Schur method):
//   A^T X + X A - X B R^-1 B^T X + Q = 0,   K = R^-1 B^T X,   u = -K x.
// Verified a posteriori: relative Riccati residual, symmetry and eig(A - B K).
#pragma once

#include <Eigen/Core>

namespace fahv::synthesis {

struct LqrResult {
  Eigen::MatrixXd X;   ///< stabilizing Riccati solution
  Eigen::MatrixXd K;   ///< R^-1 B^T X
  double rcond = 0.0;  ///< SB02OD's reciprocal condition estimate
  int info = 0;        ///< SB02OD INFO (0 = success)
  double riccati_residual_rel =
      0.0;  ///< ||Res||_F / (||A^T X|| + ||X A|| + ||X B R^-1 B^T X|| + ||Q||)
  double max_real_eig_closed = 0.0;  ///< max Re eig(A - B K)
};

/// Throws std::runtime_error naming the failed check (INFO, residual above
/// 1e-10, or A - B K not Hurwitz).
LqrResult solve_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R);

}  // namespace fahv::synthesis
