// Trim of the FAHV model (method.md §3): at given (h, V, gamma) find
// alpha, Phi, delta_e, eta1, eta2 with theta = alpha + gamma, Q = 0, eta_dot = 0
// such that V_dot = alpha_dot = Q_dot = eta1_dd = eta2_dd = 0 (h_dot = V sin(gamma)).
// Ipopt solves it as an equality-constrained NLP in scaled unknowns; a Newton
// polish on the square 5x5 system follows. The result is verified a posteriori.
#pragma once

#include <string>

#include "fahv/model/state.hpp"
#include "fahv/model/vehicle_params.hpp"
#include "fahv/synthesis/design_config.hpp"

namespace fahv::synthesis {

struct TrimResult {
  model::State x = model::State::Zero();      ///< x*
  model::Input u = model::Input::Zero();      ///< u*
  model::State x_dot = model::State::Zero();  ///< f(x*, u*)
  /// ||Dx^-1 (x_dot - [V sin(gamma), 0, ...])||_2, 1/s (scaled units).
  double residual_scaled = 0.0;
  std::string ipopt_status;  ///< e.g. "Solve_Succeeded"
  int ipopt_iterations = 0;
  double ipopt_residual_scaled = 0.0;  ///< before the Newton polish
  int newton_steps = 0;
};

/// Solves the trim; throws std::runtime_error (with the residual) if Ipopt
/// fails or the polished residual is not below design.residual_tolerance.
TrimResult solve_trim(const model::VehicleParams& p, const TrimDesign& design,
                      const model::State& state_scale);

/// The paper's Table 1 point: h = 85000 ft, V = 7702.0808 ft/s,
/// alpha = theta = 1.5153 deg, Q = 0, Phi = 0.2514, delta_e = 11.4635 deg,
/// eta_i at their static deflections N_i/omega_i^2 (eta_dot = 0).
struct Table1Point {
  model::State x = model::State::Zero();
  model::Input u = model::Input::Zero();
  model::State x_dot = model::State::Zero();  ///< f(x, u): NOT zero (method.md §3)
  double residual_scaled = 0.0;               ///< ||Dx^-1 x_dot||_2
};
Table1Point table1_residual(const model::VehicleParams& p, const model::State& state_scale);

/// ||Dx^-1 (x_dot - x_dot_cmd)||_2 with x_dot_cmd = [V sin(gamma), 0, ..., 0].
double trim_residual_scaled(const model::State& x_dot, const model::State& x,
                            const model::State& state_scale);

}  // namespace fahv::synthesis
