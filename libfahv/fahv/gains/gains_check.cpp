// check_relations / measure_relations (gains_check.hpp). Tolerances, and why:
//
// - Relations the synthesis computes by plain arithmetic (Am = A - B M,
//   Bm = B G, Am_a = Abar - Bbar K, (S B)^-1 S Am, ||S Dx||_2, P = P^T) are
//   compared componentwise: |residual_ij| <= tol * (|terms|)_ij, the bound of
//   the rounding error of the products (Higham, Ch. 3), which any diagonal
//   scaling leaves unchanged. The synthesis meets them at ~1e-16 (its own
//   file: 0); changing one significant digit of an entry, the leading one or
//   the sixth, moves the residual above 1e-13 (tested on every entry).
// - Relations that involve an inverse (S = B^T P^-1, (S B)^-1) are compared
//   as the residuals S P - B^T and (S B)^-1 (S B) - I, normwise in scaled
//   coordinates, relative to the norms of their terms (a backward error,
//   ~1e-16 * cond for the synthesis' inverses).
// - Hurwitz, P > 0 and Theorem 1 are sign conditions on eigenvalues, with a
//   margin relative to the matrix's norm well above its eigenvalues' round-off
//   (n eps ||.||): "negative definite" means so in double precision.
#include "fahv/gains/gains_check.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fahv/config/param_reader.hpp"
#include "fahv/theorem1/theorem1.hpp"

namespace fahv::gains {
namespace {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

// Componentwise: the rounding of these products (inner dimension <= 11) is at
// most gamma_11 ~ 1.2e-15 of the bound, in the synthesis and again here, so
// 1e-13 is 40 times above the worst case; the synthesis' own file measures 0.
// A change of relative size 1e-6 in an entry that contributes 1e-6 of the
// bound (A's Q-row entries beside B M) still shows.
constexpr double kArithmeticTol = 1e-13;
// Normwise backward error of a computed inverse (cond(P_bar) ~ 1e5 here).
constexpr double kInverseTol = 1e-10;
// Eigenvalue margins, relative to the norm of the matrix (>> n eps).
constexpr double kDefiniteTol = 1e-10;
// -C Am^-1 Bm = I (unit steady-state gain), the synthesis' own tolerance.
constexpr double kDcGainTol = 1e-8;

struct Worst {
  double value = 0.0;
  Eigen::Index i = 0, j = 0;
};

// max_ij |R_ij| / bound_ij (0/0 counts as 0, x/0 as infinity).
Worst componentwise(const Mat& R, const Mat& bound) {
  Worst w;
  for (Eigen::Index j = 0; j < R.cols(); ++j)
    for (Eigen::Index i = 0; i < R.rows(); ++i) {
      const double r = std::abs(R(i, j));
      const double v = r == 0.0            ? 0.0
                       : bound(i, j) > 0.0 ? r / bound(i, j)
                                           : std::numeric_limits<double>::infinity();
      if (!(v <= w.value)) w = {v, i, j};
    }
  return w;
}

std::string entry(const std::string& key, const Worst& w) {
  return key + "[" + std::to_string(w.i) + "][" + std::to_string(w.j) + "]";
}

Relation arithmetic(const std::string& key, const std::string& relation, const Mat& R,
                    const Mat& bound) {
  const Worst w = componentwise(R, bound);
  return {key,  relation,     "componentwise relative residual", w.value, kArithmeticTol,
          true, entry(key, w)};
}

// The matrices of one sliding-mode design: the paper's (9 states) or the
// augmented one of asmc_integral (11).
struct Design {
  std::string prefix;  // "" or "asmc_integral."
  Mat Am, B, P, S, SB_inv, SB_inv_S_Am;
  Vec scale;  // of the states
  double mu, r, r_margin, S_norm;
};

void surface_relations(const Design& d, std::vector<Relation>& out) {
  const std::string& p = d.prefix;
  const Mat D = d.scale.asDiagonal(), D_inv = d.scale.cwiseInverse().asDiagonal();
  // Theorem 1: P = P^T (the synthesis writes the symmetric part, exactly).
  out.push_back(arithmetic(p + "P", "P = P^T (Theorem 1)", d.P - d.P.transpose(),
                           d.P.cwiseAbs() + d.P.transpose().cwiseAbs()));
  // Eq. 4: Am Hurwitz (eigenvalues do not depend on the scaling).
  const double max_re = d.Am.eigenvalues().real().maxCoeff();
  out.push_back({p + "Am", "Am Hurwitz (Eq. 4)", "max Re eig(Am) 1/s", max_re, 0.0, false, ""});
  // Eq. 9: S = B^T P^-1, as S P = B^T, scaled: (S D)(D^-1 P D^-1) = B^T D^-1.
  const Mat S_bar = d.S * D, P_bar = D_inv * d.P * D_inv, B_bar = D_inv * d.B;
  out.push_back(
      {p + "S", "S = B^T P^-1 (Eq. 9)", "||S P - B^T|| / (||S|| ||P|| + ||B||), scaled",
       (S_bar * P_bar - B_bar.transpose()).norm() / (S_bar.norm() * P_bar.norm() + B_bar.norm()),
       kInverseTol, true, ""});
  // Eq. 24: (S B)^-1, as (S B)^-1 (S B) = I (invariant under the input scaling).
  const Mat SB = d.S * d.B;
  const Mat I = Mat::Identity(SB.rows(), SB.cols());
  out.push_back(
      {p + "SB_inv", "SB_inv = (S B)^-1 (Eq. 24)", "||SB_inv S B - I|| / (||SB_inv|| ||S B|| + 1)",
       (d.SB_inv * SB - I).norm() / (d.SB_inv.norm() * SB.norm() + 1.0), kInverseTol, true, ""});
  // Eq. 24: the law's product, as the synthesis forms it.
  out.push_back(arithmetic(
      p + "SB_inv_S_Am", "SB_inv_S_Am = (S B)^-1 S Am (Eq. 24)",
      d.SB_inv_S_Am - d.SB_inv * d.S * d.Am,
      d.SB_inv_S_Am.cwiseAbs() + d.SB_inv.cwiseAbs() * d.S.cwiseAbs() * d.Am.cwiseAbs()));
  // Eq. 24-25: ||S|| in the scaled norm.
  const double sigma = Eigen::JacobiSVD<Mat>(S_bar).singularValues()(0);
  out.push_back({p + "S_norm", "S_norm = ||S diag(scale)||_2 (Eq. 24-25)",
                 "|S_norm - ||S D||_2| / ||S D||_2", std::abs(d.S_norm - sigma) / sigma,
                 kArithmeticTol, true, ""});
  // The r the LMI was solved for is certified: r <= r_margin (bisection).
  out.push_back({p + "r", "r <= r_margin (Theorem 1, certified margin)", "r / r_margin",
                 d.r / d.r_margin, 1.0, true, ""});
  // Theorem 1 re-checked a posteriori with the file's own P, mu, r (the
  // synthesis' verify_lmi), in the scaled coordinates it was solved in.
  const theorem1::LmiCheck c = theorem1::verify_lmi(D_inv * d.Am * D, B_bar, P_bar, d.mu, d.r);
  out.push_back({p + "P", "P > 0 (Theorem 1)", "-min eig(P) / ||P||, scaled",
                 -c.min_eig_P / c.norm_P, -kDefiniteTol, true, ""});
  out.push_back({p + "P", "X < 0 (Theorem 1, Eq. 19) with the file's P, mu, r",
                 "max eig(X) / ||X||, scaled", c.max_eig_X / c.norm_X, -kDefiniteTol, true, ""});
  out.push_back({p + "P", "the Schur-form LMI < 0 (Theorem 1) with the file's P, mu, r",
                 "max eig / ||LMI||, scaled", c.max_eig_lmi / c.norm_lmi, -kDefiniteTol, true, ""});
}

}  // namespace

std::vector<Relation> measure_relations(const Gains& g) {
  std::vector<Relation> out;
  // Assumption 3, Eq. 4: Am = A - B M and Bm = B G, as the synthesis forms them.
  const auto BM = (g.B.cwiseAbs() * g.M.cwiseAbs()).eval();
  out.push_back(arithmetic("Am", "A - Am = B M (Assumption 3, Eq. 4)", g.Am - (g.A - g.B * g.M),
                           g.Am.cwiseAbs() + g.A.cwiseAbs() + BM));
  out.push_back(arithmetic("Bm", "Bm = B G (Assumption 3, Eq. 4)", g.Bm - g.B * g.G,
                           g.Bm.cwiseAbs() + g.B.cwiseAbs() * g.G.cwiseAbs()));
  // G = -(C Am^-1 B)^-1: unit steady-state gain from r to y = [V, h].
  const Eigen::FullPivLU<model::StateMatrix> am_lu(g.Am);
  const Eigen::Matrix2d dc = -(g.C * am_lu.solve(g.Bm));
  out.push_back({"G", "G = -(C Am^-1 B)^-1 (unit steady-state gain, method.md §4)",
                 "||-C Am^-1 Bm - I||", (dc - Eigen::Matrix2d::Identity()).norm(), kDcGainTol, true,
                 ""});
  surface_relations({"", g.Am, g.B, g.P, g.S, g.SB_inv, g.SB_inv_S_Am, g.state_scale, g.mu, g.r,
                     g.r_margin, g.S_norm},
                    out);
  if (g.integral) {
    const IntegralGains& ig = *g.integral;
    // Abar = [Am 0; C 0], Bbar = [B; 0] from the core design (integral_design.hpp).
    AugMatrix Abar = AugMatrix::Zero();
    Abar.topLeftCorner<model::kNumStates, model::kNumStates>() = g.Am;
    Abar.bottomLeftCorner<kNumIntegrals, model::kNumStates>() = g.C;
    AugInputMatrix Bbar = AugInputMatrix::Zero();
    Bbar.topRows<model::kNumStates>() = g.B;
    out.push_back(
        arithmetic("asmc_integral.Am", "Am_a = Abar - Bbar K, Abar = [Am 0; C 0]",
                   ig.Am - (Abar - Bbar * ig.K),
                   ig.Am.cwiseAbs() + Abar.cwiseAbs() + Bbar.cwiseAbs() * ig.K.cwiseAbs()));
    AugVector scale;
    scale << g.state_scale, ig.integral_scale;
    surface_relations({"asmc_integral.", ig.Am, Bbar, ig.P, ig.S, ig.SB_inv, ig.SB_inv_S_Am, scale,
                       ig.mu, ig.r, ig.r_margin, ig.S_norm},
                      out);
  }
  return out;
}

void check_relations(const Gains& g, const std::string& file) {
  for (const Relation& r : measure_relations(g)) {
    if (r.passed()) continue;
    char value[32], bound[32];
    std::snprintf(value, sizeof value, "%.6g", r.value);
    std::snprintf(bound, sizeof bound, "%.6g", r.bound);
    throw config::ConfigError(
        file + ": key '" + r.key + "' = '" + value + "': expected " + r.relation + ": " +
        r.measure + " " + (r.at_most ? "<= " : "< ") + bound +
        (r.where.empty() ? "" : " (worst entry " + r.where + ")") +
        "; the file's numbers are not gains synthesis_tool computed (edited, or damaged, "
        "before its content digest was written): run synthesis_tool again");
  }
}

}  // namespace fahv::gains
