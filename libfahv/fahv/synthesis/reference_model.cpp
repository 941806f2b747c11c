#include "fahv/synthesis/reference_model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <sstream>
#include <stdexcept>

namespace fahv::synthesis {

ReferenceModel design_reference_model(const LinearSystem& sys, const model::State& Dx,
                                      const model::Input& Du, const model::State& q_weight,
                                      const model::Input& r_weight) {
  ReferenceModel rm;
  const Eigen::MatrixXd Qw = q_weight.asDiagonal();
  const Eigen::MatrixXd Rw = r_weight.asDiagonal();
  rm.lqr = solve_lqr(sys.A_bar, sys.B_bar, Qw, Rw);
  // u_bar = -K_bar x_bar  =>  u = -(Du K_bar Dx^-1) x = -M x.
  rm.M = Du.asDiagonal() * rm.lqr.K * Dx.cwiseInverse().asDiagonal();
  rm.Am = sys.A - sys.B * rm.M;
  rm.eig_Am = rm.Am.eigenvalues();
  rm.max_real_eig_Am = rm.eig_Am.real().maxCoeff();
  if (!(rm.max_real_eig_Am < 0.0)) {
    std::ostringstream os;
    os << "reference model: Am is not Hurwitz (max Re eig = " << rm.max_real_eig_Am << ")";
    throw std::runtime_error(os.str());
  }
  const Eigen::FullPivLU<model::StateMatrix> am_lu(rm.Am);
  const Eigen::Matrix2d CAmB = sys.C * am_lu.solve(sys.B);
  const Eigen::FullPivLU<Eigen::Matrix2d> dc_lu(CAmB);
  if (!dc_lu.isInvertible() || dc_lu.rcond() < 1e-14)
    throw std::runtime_error("reference model: C Am^-1 B is singular; no unit steady-state gain");
  rm.G = -dc_lu.inverse();  // unit steady-state gain from r to y
  rm.Bm = sys.B * rm.G;
  rm.matching_A_rel = (sys.A - rm.Am - sys.B * rm.M).norm() / sys.A.norm();
  rm.matching_B_rel = (rm.Bm - sys.B * rm.G).norm() / rm.Bm.norm();
  rm.dc_gain_error = (-(sys.C * am_lu.solve(rm.Bm)) - Eigen::Matrix2d::Identity()).norm();
  std::ostringstream os;
  if (!(rm.matching_A_rel < 1e-12))
    os << "reference model: ||A - Am - B M||/||A|| = " << rm.matching_A_rel << " is not round-off";
  else if (!(rm.matching_B_rel < 1e-12))
    os << "reference model: ||Bm - B G||/||Bm|| = " << rm.matching_B_rel << " is not round-off";
  else if (!(rm.dc_gain_error < 1e-8))
    os << "reference model: ||-C Am^-1 Bm - I|| = " << rm.dc_gain_error << " (not unit gain)";
  if (!os.str().empty()) throw std::runtime_error(os.str());
  return rm;
}

}  // namespace fahv::synthesis
