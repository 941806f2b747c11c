#include "fahv/synthesis/integral_design.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace fahv::synthesis {
namespace {

constexpr int kN = model::kNumStates;
constexpr int kNa = gains::kNumAugStates;

std::string g6(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

IntegralDesignResult design_integral(const LinearSystem& sys, const ReferenceModel& ref,
                                     const DesignConfig& d) {
  if (!d.integral) throw std::logic_error("design_integral: the design has no asmc_integral");
  const IntegralDesign& id = *d.integral;
  IntegralDesignResult res;
  // Eq. 8 augmented: e_a_dot = Abar e_a + Bbar v, zeta_dot = C e.
  res.Abar.topLeftCorner<kN, kN>() = ref.Am;
  res.Abar.bottomLeftCorner<gains::kNumIntegrals, kN>() = sys.C;
  res.Bbar.topRows<kN>() = sys.B;
  res.scale << d.state_scale, id.scale;
  const gains::AugMatrix Dx = res.scale.asDiagonal();
  const gains::AugMatrix Dx_inv = res.scale.cwiseInverse().asDiagonal();
  const Eigen::Matrix2d Du = d.input_scale.asDiagonal();

  // Augmented LQR (scaled coordinates, like the reference model's).
  const gains::AugMatrix A_s = Dx_inv * res.Abar * Dx;
  const gains::AugInputMatrix B_s = Dx_inv * res.Bbar * Du;
  gains::AugVector qw;
  qw << d.lqr_state_weight, id.lqr_weight;
  res.lqr = solve_lqr(A_s, B_s, qw.asDiagonal().toDenseMatrix(),
                      d.lqr_input_weight.asDiagonal().toDenseMatrix());
  gains::IntegralGains& g = res.gains;
  g.integral_scale = id.scale;
  g.K = Du * res.lqr.K * Dx_inv;  // u_bar = -K_bar e_bar  =>  v = -(Du K_bar Dx^-1) e_a
  g.Am = res.Abar - res.Bbar * g.K;
  res.eig_Am = g.Am.eigenvalues();
  res.max_real_eig_Am = res.eig_Am.real().maxCoeff();
  if (!(res.max_real_eig_Am < 0.0))
    throw std::runtime_error("augmented reference model: Am is not Hurwitz (max Re eig = " +
                             g6(res.max_real_eig_Am) + ")");
  res.matching_rel = (res.Abar - g.Am - res.Bbar * g.K).norm() / res.Abar.norm();
  if (!(res.matching_rel < 1e-12))
    throw std::runtime_error("augmented reference model: ||Abar - Am - Bbar K||/||Abar|| = " +
                             g6(res.matching_rel) + " is not round-off");

  // Theorem 1 on (Am_a, Bbar), scaled: margin, then the r used.
  const gains::AugMatrix Am_s = Dx_inv * g.Am * Dx;
  const gains::AugInputMatrix B_sur = Dx_inv * res.Bbar;
  res.margin = find_margin(Am_s, B_sur, d.lmi.bisection_initial_r,
                           d.lmi.bisection_relative_tolerance, d.lmi.feasibility_tolerance);
  const double r = id.lmi.r_is_fraction ? id.lmi.r_fraction * res.margin.r_margin : id.lmi.r_value;
  res.lmi = solve_lmi(Am_s, B_sur, r, d.lmi.feasibility_tolerance);
  if (!res.lmi.feasible) {
    std::ostringstream os;
    os << "the augmented Theorem 1 LMI is infeasible at r = " << r
       << " (certified margin r* = " << res.margin.r_margin << "); CSDP status "
       << res.lmi.csdp_status << ", t = " << res.lmi.t
       << (res.lmi.check.passed ? "" : "; verification: " + res.lmi.check.diagnostic)
       << ". No gains file written.";
    throw std::runtime_error(os.str());
  }
  if (!res.margin.at_margin.check.passed)
    throw std::runtime_error("augmented LMI: the solution at the certified margin fails: " +
                             res.margin.at_margin.check.diagnostic);

  // Surface and law in physical units.
  g.P = Dx * res.lmi.P_bar * Dx;
  g.P = 0.5 * (g.P + g.P.transpose());
  g.mu = res.lmi.mu;
  g.r = r;
  g.r_margin = std::max(res.margin.r_margin, r);  // >= r, as in pipeline.cpp
  // A posteriori: the P written, scaled back, satisfies the LMI at r.
  res.recheck = verify_lmi(Am_s, B_sur, Dx_inv * g.P * Dx_inv, g.mu, r);
  if (!res.recheck.passed)
    throw std::runtime_error("augmented LMI: the written P fails: " + res.recheck.diagnostic);
  const gains::AugMatrix P_inv = Dx_inv * gains::AugMatrix(res.lmi.P_bar).inverse() * Dx_inv;
  g.S = res.Bbar.transpose() * P_inv;  // S = Bbar^T P^-1 (Eq. 9)
  const gains::InputSquare SB = g.S * res.Bbar;
  const Eigen::FullPivLU<gains::InputSquare> sb_lu(SB);
  res.sb_rcond = sb_lu.rcond();
  if (!sb_lu.isInvertible() || sb_lu.rcond() < 1e-12)
    throw std::runtime_error("S Bbar is singular (rcond " + g6(sb_lu.rcond()) + ")");
  g.SB_inv = sb_lu.inverse();
  g.SB_inv_S_Am = g.SB_inv * g.S * g.Am;
  g.S_norm = Eigen::JacobiSVD<Eigen::MatrixXd>(g.S * Dx).singularValues()(0);
  g.q = id.q;
  g.delta = id.delta;
  res.p_min_phys = Eigen::SelfAdjointEigenSolver<gains::AugMatrix>(g.P).eigenvalues().minCoeff();
  if (!(res.p_min_phys > 0.0)) throw std::runtime_error("augmented P is not positive definite");
  // The law's linear part -K e_a - (S Bbar)^-1 S Am_a e_a equals the
  // equivalent control -(S Bbar)^-1 S Abar e_a: K leaves the surface unchanged.
  const gains::AugSurface eq = g.SB_inv * g.S * res.Abar;
  res.identity_rel = (g.K + g.SB_inv_S_Am - eq).norm() / eq.norm();
  if (!(res.identity_rel < 1e-8))
    throw std::runtime_error("augmented law: K + (S B)^-1 S Am differs from (S B)^-1 S Abar by " +
                             g6(res.identity_rel) + " (relative)");
  // Sliding dynamics on s = 0: e_a = W z, W an orthonormal basis of null(S).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g.S * Dx, Eigen::ComputeFullV);
  const Eigen::MatrixXd W = Dx * svd.matrixV().rightCols(kNa - model::kNumInputs);
  const Eigen::MatrixXd W_pinv = W.completeOrthogonalDecomposition().pseudoInverse();
  const gains::AugMatrix closed =
      (gains::AugMatrix::Identity() - res.Bbar * g.SB_inv * g.S) * res.Abar;
  res.eig_sliding = (W_pinv * closed * W).eigenvalues();
  res.max_real_eig_sliding = res.eig_sliding.real().maxCoeff();
  if (!(res.max_real_eig_sliding < 0.0))
    throw std::runtime_error("augmented sliding dynamics are not Hurwitz (max Re eig = " +
                             g6(res.max_real_eig_sliding) + ")");
  return res;
}

void record_integral_checks(const IntegralDesignResult& r, std::map<std::string, double>& c) {
  c["integral_lqr_riccati_residual_rel"] = r.lqr.riccati_residual_rel;
  c["integral_lqr_rcond"] = r.lqr.rcond;
  c["integral_Am_max_real_eig"] = r.max_real_eig_Am;
  c["integral_matching_rel"] = r.matching_rel;
  c["integral_law_identity_rel"] = r.identity_rel;
  c["integral_sliding_max_real_eig"] = r.max_real_eig_sliding;
  c["integral_lmi_t"] = r.lmi.t;
  c["integral_lmi_max_eig_X"] = r.recheck.max_eig_X;
  c["integral_lmi_max_eig_schur"] = r.recheck.max_eig_lmi;
  c["integral_lmi_min_eig_P_bar"] = r.recheck.min_eig_P;
  c["integral_lmi_min_eig_P_physical"] = r.p_min_phys;
  c["integral_lmi_r_infeasible"] = r.margin.r_infeasible;
  c["integral_lmi_margin_max_eig_X"] = r.margin.at_margin.check.max_eig_X;
  c["integral_SB_rcond"] = r.sb_rcond;
}

}  // namespace fahv::synthesis
