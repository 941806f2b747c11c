// Reference model (Eq. 4) with the matching conditions of Assumption 3
// (method.md §4): Am = A - B M, Bm = B G, M the LQR gain (u = -M x) designed
// in scaled coordinates, G = -(C Am^-1 B)^-1 (unit steady-state gain r -> y).
#pragma once

#include "fahv/model/state.hpp"
#include "fahv/synthesis/linear_system.hpp"
#include "fahv/synthesis/lqr.hpp"

namespace fahv::synthesis {

struct ReferenceModel {
  Eigen::Matrix<double, model::kNumInputs, model::kNumStates> M;  ///< A - Am = B M
  Eigen::Matrix<double, model::kNumInputs, model::kNumInputs> G;  ///< Bm = B G
  model::StateMatrix Am;
  model::InputMatrix Bm;
  Eigen::VectorXcd eig_Am;     ///< eigenvalues of Am, 1/s
  LqrResult lqr;               ///< in scaled coordinates
  double matching_A_rel = 0;   ///< ||A - Am - B M||_F / ||A||_F
  double matching_B_rel = 0;   ///< ||Bm - B G||_F / ||B G||_F
  double dc_gain_error = 0;    ///< ||-C Am^-1 Bm - I||_F
  double max_real_eig_Am = 0;  ///< 1/s
};

/// Throws std::runtime_error if a check fails (Am not Hurwitz, C Am^-1 B
/// singular, matching or DC gain not at round-off).
ReferenceModel design_reference_model(const LinearSystem& sys, const model::State& Dx,
                                      const model::Input& Du, const model::State& q_weight,
                                      const model::Input& r_weight);

}  // namespace fahv::synthesis
