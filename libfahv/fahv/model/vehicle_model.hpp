// The longitudinal FAHV model of Hu, Wu, Hu & Gao (2012), Eq. 1, as a pure function
//   x_dot = f(x, u; params)
// with its exact Jacobians (forward-mode automatic differentiation, not finite
// differences). The model knows nothing of integration; see fahv/sim.
//
//   h_dot     = V sin(theta - alpha)
//   V_dot     = (T cos(alpha) - D)/m - g sin(theta - alpha)
//   alpha_dot = -(T sin(alpha) + L)/(m V) + Q + (g/V) cos(theta - alpha)
//   theta_dot = Q
//   Iyy Q_dot = M + psi1 eta1_dd + psi2 eta2_dd
//   k1 eta1_dd = -2 zeta1 omega1 eta1_d - omega1^2 eta1 + N1 - psi1 M/Iyy - psi1 psi2 eta2_dd/Iyy
//   k2 eta2_dd = -2 zeta2 omega2 eta2_d - omega2^2 eta2 + N2 - psi2 M/Iyy - psi2 psi1 eta1_dd/Iyy
//   k_i = 1 + psi_i^2/Iyy
// The last three are solved together as a 3x3 linear system for (Q_dot, eta1_dd, eta2_dd).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "fahv/model/state.hpp"
#include "fahv/model/vehicle_params.hpp"

namespace fahv::model {

/// Raised when the model is evaluated outside its domain (V <= 0, non-finite
/// state or input); the message lists the offending state and input.
class ModelDomainError : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

/// Aerodynamic and propulsive quantities at one point (all per unit span).
template <typename T>
struct ForcesT {
  T rho;     ///< air density, slug/ft^3
  T qbar;    ///< dynamic pressure, lbf/ft^2
  T thrust;  ///< T, lbf/ft
  T lift;    ///< L, lbf/ft
  T drag;    ///< D, lbf/ft
  T moment;  ///< M, lbf*ft/ft
  T N1;      ///< first generalized elastic force, 1/s^2
  T N2;      ///< second generalized elastic force, 1/s^2
};
using Forces = ForcesT<double>;

/// Curve fits of the control-oriented model (method.md §1).
template <typename T>
ForcesT<T> compute_forces(const VehicleParams& p, const T& h, const T& V, const T& alpha,
                          const T& Phi, const T& delta_e) {
  using std::exp;
  ForcesT<T> f;
  f.rho = p.rho0 * exp(-(h - p.h0) / p.hs);
  f.qbar = 0.5 * f.rho * V * V;
  const T a2 = alpha * alpha;
  const T a3 = a2 * alpha;
  const T CL = p.CL_alpha * alpha + p.CL_delta_e * delta_e + p.CL_0;
  const T CD = p.CD_alpha2 * a2 + p.CD_alpha * alpha + p.CD_delta_e2 * delta_e * delta_e +
               p.CD_delta_e * delta_e + p.CD_0;
  const T CM = p.CM_alpha2 * a2 + p.CM_alpha * alpha + p.CM_0 + p.c_e * delta_e;
  const auto& b = p.beta;
  f.thrust = (b[0] * Phi + b[1]) * a3 + (b[2] * Phi + b[3]) * a2 + (b[4] * Phi + b[5]) * alpha +
             (b[6] * Phi + b[7]);
  f.lift = f.qbar * p.S * CL;
  f.drag = f.qbar * p.S * CD;
  f.moment = p.zT * f.thrust + f.qbar * p.S * p.cbar * CM;
  f.N1 = p.N1_alpha2 * a2 + p.N1_alpha * alpha + p.N1_0;
  f.N2 = p.N2_alpha2 * a2 + p.N2_alpha * alpha + p.N2_delta_e * delta_e + p.N2_0;
  return f;
}

/// Right-hand side of Eq. 1 for any scalar type (double or an AutoDiff scalar).
/// No domain check here: see state_derivative() for the checked double version.
template <typename T>
StateT<T> state_derivative_t(const VehicleParams& p, const StateT<T>& x, const InputT<T>& u) {
  using std::cos;
  using std::sin;
  // Copies, not references: xd may alias x as far as the compiler knows, and
  // a reload of alpha after a store to xd would keep it from fusing sin(alpha)
  // and cos(alpha) into one sincos call.
  const T h = x(kH);
  const T V = x(kV);
  const T alpha = x(kAlpha);
  const T theta = x(kTheta);
  const ForcesT<T> f = compute_forces<T>(p, h, V, alpha, u(kPhi), u(kDeltaE));
  const T gamma = theta - alpha;

  StateT<T> xd;
  xd(kH) = V * sin(gamma);
  xd(kV) = (f.thrust * cos(alpha) - f.drag) / p.m - p.g * sin(gamma);
  xd(kAlpha) = -(f.thrust * sin(alpha) + f.lift) / (p.m * V) + x(kQ) + (p.g / V) * cos(gamma);
  xd(kTheta) = x(kQ);
  xd(kEta1) = x(kEta1Dot);
  xd(kEta2) = x(kEta2Dot);

  // Elastic forcing without the coupling terms.
  const T r1 = -2.0 * p.zeta1 * p.omega1 * x(kEta1Dot) - p.omega1 * p.omega1 * x(kEta1) + f.N1;
  const T r2 = -2.0 * p.zeta2 * p.omega2 * x(kEta2Dot) - p.omega2 * p.omega2 * x(kEta2) + f.N2;
  if (p.psi1 == 0.0 && p.psi2 == 0.0) {
    // Decoupled (the default): Q_dot = M/Iyy, eta_i_dd = r_i.
    xd(kQ) = f.moment / p.Iyy;
    xd(kEta1Dot) = r1;
    xd(kEta2Dot) = r2;
    return xd;
  }
  // Coupled: the 3x3 system  K z = b  for z = (Q_dot, eta1_dd, eta2_dd),
  //   [ Iyy   -psi1            -psi2          ] z = [ M               ]
  //   [ 0      k1               psi1 psi2/Iyy ]     [ r1 - psi1 M/Iyy ]
  //   [ 0      psi1 psi2/Iyy    k2            ]     [ r2 - psi2 M/Iyy ]
  // solved by Cramer's rule (well conditioned: the 2x2 block is diagonally dominant).
  const double Iyy = p.Iyy;
  const double k1 = 1.0 + p.psi1 * p.psi1 / Iyy;
  const double k2 = 1.0 + p.psi2 * p.psi2 / Iyy;
  const double c12 = p.psi1 * p.psi2 / Iyy;
  const T b1 = r1 - p.psi1 * f.moment / Iyy;
  const T b2 = r2 - p.psi2 * f.moment / Iyy;
  const double det2 = k1 * k2 - c12 * c12;
  const T eta1_dd = (k2 * b1 - c12 * b2) / det2;
  const T eta2_dd = (k1 * b2 - c12 * b1) / det2;
  xd(kQ) = (f.moment + p.psi1 * eta1_dd + p.psi2 * eta2_dd) / Iyy;
  xd(kEta1Dot) = eta1_dd;
  xd(kEta2Dot) = eta2_dd;
  return xd;
}

/// Throws ModelDomainError if x or u is non-finite or V <= 0.
void check_domain(const State& x, const Input& u);

/// Forces at (x, u), domain-checked.
Forces forces(const VehicleParams& p, const State& x, const Input& u);

/// x_dot = f(x, u) (Eq. 1), domain-checked.
State state_derivative(const VehicleParams& p, const State& x, const Input& u);

/// Exact Jacobians at (x, u).
struct Linearization {
  State x_dot;    ///< f(x, u)
  StateMatrix A;  ///< df/dx
  InputMatrix B;  ///< df/du
};
Linearization linearize(const VehicleParams& p, const State& x, const Input& u);

/// Human-readable "h = ... ft, V = ... ft/s, ..." of a state and input.
std::string describe_point(const State& x, const Input& u);

}  // namespace fahv::model
