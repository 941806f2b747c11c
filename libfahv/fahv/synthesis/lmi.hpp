// Theorem 1 of the paper as an LMI in (P, mu) (method.md §5, Schur form of
// the inequality in the proof, Eq. 19), solved by CSDP in scaled coordinates:
//
//   [ Bt^T (Am P + P Am^T + mu I) Bt    Bt^T P    ]
//   [ P Bt                              -(mu/r^2) I ]  < 0,   P > 0,
//
// Bt an orthonormal basis of null(B^T). Any n states and m < n inputs: the
// paper's 9-state design and the 11-state one of asmc_integral. Posed with a margin:
//   maximize t  s.t.  LMI <= -t I,  P >= t I,  trace(P) + mu <= 1,
// feasible iff t > tol * min(1, 1/r^2) and the a-posteriori check passes.
// The solution is normalized to lambda_min(P) = 1 (the LMI is homogeneous).
#pragma once

#include <string>

#include "fahv/model/state.hpp"
#include "fahv/theorem1/theorem1.hpp"

namespace fahv::synthesis {

// The a-posteriori check lives in fahv/theorem1 (pure Eigen), which every
// reader of a gains file uses too; these names are the solver's API.
using theorem1::LmiCheck;
using theorem1::null_basis;
using theorem1::verify_lmi;

struct LmiSolution {
  double r = 0.0;
  bool feasible = false;
  int csdp_status = -1;  ///< easy_sdp return code (0 success, 3 partial success)
  double t = 0.0;        ///< optimal margin (before normalization)
  double t_tolerance = 0.0;
  Eigen::MatrixXd P_bar;  ///< scaled, lambda_min = 1 (n x n)
  double mu = 0.0;        ///< 1/epsilon, matched to the normalized P_bar
  LmiCheck check;
};

/// One SDP at r. Never throws for infeasibility (feasible = false).
LmiSolution solve_lmi(const Eigen::MatrixXd& Am_bar, const Eigen::MatrixXd& B_bar, double r,
                      double feasibility_tolerance);

struct MarginResult {
  double r_margin = 0.0;      ///< largest r found feasible (r_lo)
  double r_infeasible = 0.0;  ///< smallest r found infeasible (r_hi)
  int sdp_solves = 0;
  LmiSolution at_margin;  ///< solution at r_margin
};

/// Bracket and bisect (geometric) until r_hi / r_lo - 1 < relative_tolerance.
/// Throws std::runtime_error if no feasible r is found.
MarginResult find_margin(const Eigen::MatrixXd& Am_bar, const Eigen::MatrixXd& B_bar,
                         double initial_r, double relative_tolerance, double feasibility_tolerance);

}  // namespace fahv::synthesis
