// Linearization at the trim (Eq. 2) and the controllability / stabilizability
// checks, all on scaled matrices A_bar = Dx^-1 A Dx, B_bar = Dx^-1 B Du.
#pragma once

#include <complex>
#include <vector>

#include "fahv/model/state.hpp"
#include "fahv/model/vehicle_params.hpp"

namespace fahv::synthesis {

struct LinearSystem {
  model::StateMatrix A = model::StateMatrix::Zero();      ///< df/dx at the trim (physical)
  model::InputMatrix B = model::InputMatrix::Zero();      ///< df/du at the trim (physical)
  model::OutputMatrix C = model::OutputMatrix::Zero();    ///< y = [V, h]
  model::StateMatrix A_bar = model::StateMatrix::Zero();  ///< Dx^-1 A Dx
  model::InputMatrix B_bar = model::InputMatrix::Zero();  ///< Dx^-1 B Du
};

LinearSystem linearize_at_trim(const model::VehicleParams& p, const model::State& x_trim,
                               const model::Input& u_trim, const model::State& Dx,
                               const model::Input& Du);

struct PbhEntry {
  std::complex<double> lambda;  ///< eigenvalue of A_bar
  double sigma_min_rel = 0.0;   ///< sigma_min([lambda I - A_bar, B_bar]) / ||[A_bar B_bar]||_2
  bool unstable = false;        ///< Re(lambda) >= -1e-9 ||A_bar|| (unstable or marginal)
};

struct ControllabilityReport {
  /// Singular values of [B, A B, ..., A^8 B] with A = A_bar/||A_bar||, B = B_bar/||B_bar||.
  Eigen::VectorXd krylov_singular_values;
  int krylov_rank = 0;  ///< rank with tolerance 9*11*eps*sigma_max
  double pbh_tolerance = 1e-9;
  std::vector<PbhEntry> pbh;      ///< every eigenvalue
  double pbh_min_all = 0.0;       ///< min over all eigenvalues
  double pbh_min_unstable = 0.0;  ///< min over Re(lambda) >= -1e-9 ||A_bar|| (inf if none)
  int num_unstable = 0;           ///< eigenvalues with Re >= -1e-9 ||A_bar|| (unstable or marginal)
  bool controllable = false;      ///< PBH passes for every eigenvalue
  bool stabilizable = false;      ///< PBH passes for every unstable or marginal eigenvalue
};

ControllabilityReport check_controllability(const model::StateMatrix& A_bar,
                                            const model::InputMatrix& B_bar);

}  // namespace fahv::synthesis
