// The integral-augmented design of asmc_integral (method.md §4-6 applied to
// the tracking-error model augmented with the integrals of the V and h errors):
//
//   e_a = [e; zeta],  e = x - xm,  zeta_dot = C e  (C picks V, h),
//   e_a_dot = Abar e_a + Bbar v + [psi; 0],   Abar = [Am 0; C 0],  Bbar = [B; 0],
//
// with v = u + M x - G r the part of u beyond the model-following law. An LQR
// on (Abar, Bbar) in scaled coordinates gives K and the augmented reference
// error model Am_a = Abar - Bbar K (matching exact by construction, verified);
// Theorem 1 on (Am_a, Bbar) gives its certified margin r*, P and S = Bbar^T P^-1.
// Any steady state of e_a_dot = 0 has C e = 0: constant offsets in V and h
// (the linearization error at another operating point) are removed.
#pragma once

#include <Eigen/Core>

#include "fahv/gains/gains.hpp"
#include "fahv/synthesis/design_config.hpp"
#include "fahv/synthesis/linear_system.hpp"
#include "fahv/synthesis/lmi.hpp"
#include "fahv/synthesis/lqr.hpp"
#include "fahv/synthesis/reference_model.hpp"

namespace fahv::synthesis {

struct IntegralDesignResult {
  gains::AugMatrix Abar = gains::AugMatrix::Zero();            ///< [Am 0; C 0], physical
  gains::AugInputMatrix Bbar = gains::AugInputMatrix::Zero();  ///< [B; 0], physical
  gains::AugVector scale = gains::AugVector::Ones();           ///< [Dx; zeta scale]
  LqrResult lqr;                                               ///< scaled coordinates
  Eigen::VectorXcd eig_Am;                                     ///< of Am_a, 1/s
  double max_real_eig_Am = 0.0;
  double matching_rel = 0.0;          ///< ||Abar - Am_a - Bbar K||_F / ||Abar||_F
  double identity_rel = 0.0;          ///< ||K + (S Bbar)^-1 S Am_a - (S Bbar)^-1 S Abar|| / ||.||
  Eigen::VectorXcd eig_sliding;       ///< the 9 poles of the sliding dynamics on s = 0, 1/s
  double max_real_eig_sliding = 0.0;  ///< 1/s
  MarginResult margin;
  LmiSolution lmi;   ///< at the r used
  LmiCheck recheck;  ///< verify_lmi on the written P, mu (scaled back from physical)
  double sb_rcond = 0.0;
  double p_min_phys = 0.0;
  gains::IntegralGains gains;
};

/// Throws std::runtime_error naming the failed check (LQR, Am_a not Hurwitz,
/// matching not at round-off, LMI infeasible at the r used, S Bbar singular,
/// P not positive definite, sliding dynamics not Hurwitz).
IntegralDesignResult design_integral(const LinearSystem& sys, const ReferenceModel& ref,
                                     const DesignConfig& design);

/// The checks, named integral_*, for the gains file.
void record_integral_checks(const IntegralDesignResult& r, std::map<std::string, double>& checks);

}  // namespace fahv::synthesis
