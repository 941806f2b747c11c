#include "fahv/synthesis/linear_system.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "fahv/model/vehicle_model.hpp"

namespace fahv::synthesis {

LinearSystem linearize_at_trim(const model::VehicleParams& p, const model::State& x_trim,
                               const model::Input& u_trim, const model::State& Dx,
                               const model::Input& Du) {
  const model::Linearization lin = model::linearize(p, x_trim, u_trim);  // exact (AutoDiff)
  LinearSystem s;
  s.A = lin.A;
  s.B = lin.B;
  s.C = model::output_matrix();
  s.A_bar = Dx.cwiseInverse().asDiagonal() * s.A * Dx.asDiagonal();
  s.B_bar = Dx.cwiseInverse().asDiagonal() * s.B * Du.asDiagonal();
  return s;
}

ControllabilityReport check_controllability(const model::StateMatrix& A_bar,
                                            const model::InputMatrix& B_bar) {
  constexpr int n = model::kNumStates, m = model::kNumInputs;
  ControllabilityReport rep;

  // Krylov matrix of the normalized pair (rank is invariant under A/a, B/b).
  const double a = A_bar.operatorNorm(), b = B_bar.operatorNorm();
  const Eigen::MatrixXd An = A_bar / a;
  Eigen::MatrixXd K(n, n * m);
  Eigen::MatrixXd blk = B_bar / b;
  for (int k = 0; k < n; ++k) {
    K.middleCols(k * m, m) = blk;
    blk = An * blk;
  }
  rep.krylov_singular_values = Eigen::JacobiSVD<Eigen::MatrixXd>(K).singularValues();
  const double tol_k =
      n * n * m * std::numeric_limits<double>::epsilon() * rep.krylov_singular_values(0);
  rep.krylov_rank = static_cast<int>((rep.krylov_singular_values.array() > tol_k).count());

  // PBH: rank [lambda I - A, B] = n for each eigenvalue lambda.
  Eigen::MatrixXd AB(n, n + m);
  AB << A_bar, B_bar;
  const double scale = AB.operatorNorm();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A_bar);
  const double marginal = 1e-9 * a;  // |Re| below this counts as Re = 0
  rep.pbh_min_all = std::numeric_limits<double>::infinity();
  rep.pbh_min_unstable = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const std::complex<double> lam = es.eigenvalues()(i);
    Eigen::MatrixXcd M(n, n + m);
    M.leftCols(n) = lam * Eigen::MatrixXcd::Identity(n, n) - A_bar.cast<std::complex<double>>();
    M.rightCols(m) = B_bar.cast<std::complex<double>>();
    const double smin = Eigen::JacobiSVD<Eigen::MatrixXcd>(M).singularValues()(n - 1) / scale;
    const bool unstable = lam.real() >= -marginal;
    rep.pbh.push_back({lam, smin, unstable});
    rep.pbh_min_all = std::min(rep.pbh_min_all, smin);
    if (unstable) {  // unstable or marginal (e.g. the altitude mode)
      ++rep.num_unstable;
      rep.pbh_min_unstable = std::min(rep.pbh_min_unstable, smin);
    }
  }
  rep.controllable = rep.pbh_min_all > rep.pbh_tolerance;
  rep.stabilizable = rep.pbh_min_unstable > rep.pbh_tolerance;
  return rep;
}

}  // namespace fahv::synthesis
