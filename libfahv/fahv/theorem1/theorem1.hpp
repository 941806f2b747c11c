// Theorem 1 of the paper (method.md §5) as an a-posteriori check in double
// precision, for any n states and m < n inputs (the paper's 9-state design and
// the 11-state one of asmc_integral), in scaled coordinates:
//
//   X = Bt^T (Am P + P Am^T + eps r^2 P P + eps^-1 I) Bt < 0,   P > 0   (Eq. 19)
//
// and its Schur form, linear in (P, mu) with mu = 1/eps:
//
//   F(P, mu) = [ Bt^T (Am P + P Am^T + mu I) Bt    Bt^T P      ]
//              [ P Bt                              -(mu/r^2) I ]  < 0,
//
// Bt an orthonormal basis of null(B^T). Pure Eigen: the synthesis' solver
// (synthesis/lmi.hpp) poses the same F, and the gains reader re-checks a file.
#pragma once

#include <Eigen/Core>
#include <string>

namespace fahv::theorem1 {

struct LmiCheck {
  double max_eig_X = 0.0;    ///< X = Bt^T(Am P + P Am^T + eps r^2 P P + eps^-1 I)Bt, eps = 1/mu
  double max_eig_lmi = 0.0;  ///< of the Schur form F ((2n - m) x (2n - m))
  double min_eig_P = 0.0;
  double norm_X = 0.0;    ///< ||X||_2 = max |eig(X)|, the scale of max_eig_X's round-off
  double norm_lmi = 0.0;  ///< ||F||_2
  double norm_P = 0.0;    ///< ||P||_2 = max eig(P) (symmetric part)
  double mu = 0.0;
  bool passed = false;
  std::string diagnostic;  ///< which constraint failed and by how much ("" if passed)
};

/// Throws std::invalid_argument unless Am is n x n and B n x m with 0 < m < n.
void require_shapes(const Eigen::MatrixXd& Am, const Eigen::MatrixXd& B_bar);

/// Orthonormal basis of null(B_bar^T) (n x (n - m)), from the SVD.
Eigen::MatrixXd null_basis(const Eigen::MatrixXd& B_bar);

/// The Schur-form matrix F(P, mu) above (linear in P and mu), Bt = null_basis(B).
Eigen::MatrixXd schur_form(const Eigen::MatrixXd& Am, const Eigen::MatrixXd& Bt,
                           const Eigen::MatrixXd& P, double mu, double r);

/// The a-posteriori verification (scaled coordinates): P > 0, X < 0 and F < 0
/// (strictly, as computed; a margin is the caller's choice, from the norms).
/// Throws std::invalid_argument for inconsistent shapes.
LmiCheck verify_lmi(const Eigen::MatrixXd& Am_bar, const Eigen::MatrixXd& B_bar,
                    const Eigen::MatrixXd& P_bar, double mu, double r);

}  // namespace fahv::theorem1
