#include "fahv/model/vehicle_model.hpp"

#include <cstdio>
#include <unsupported/Eigen/AutoDiff>

namespace fahv::model {

namespace {
constexpr int kNumVars = kNumStates + kNumInputs;
using Derivatives = Eigen::Matrix<double, kNumVars, 1>;
using Dual = Eigen::AutoDiffScalar<Derivatives>;
}  // namespace

std::string describe_point(const State& x, const Input& u) {
  std::string out;
  char buf[96];
  for (int i = 0; i < kNumStates; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.*s = %.10g %.*s", i ? ", " : "",
                  static_cast<int>(kStateNames[i].size()), kStateNames[i].data(), x(i),
                  static_cast<int>(kStateUnits[i].size()), kStateUnits[i].data());
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "; Phi = %.10g, delta_e = %.10g rad", u(kPhi), u(kDeltaE));
  out += buf;
  return out;
}

void check_domain(const State& x, const Input& u) {
  if (!x.allFinite() || !u.allFinite()) {
    throw ModelDomainError("FAHV model evaluated at a non-finite point: " + describe_point(x, u));
  }
  if (!(x(kV) > 0.0)) {
    throw ModelDomainError("FAHV model evaluated with V <= 0 (the model needs V > 0): " +
                           describe_point(x, u));
  }
}

Forces forces(const VehicleParams& p, const State& x, const Input& u) {
  check_domain(x, u);
  return compute_forces<double>(p, x(kH), x(kV), x(kAlpha), u(kPhi), u(kDeltaE));
}

State state_derivative(const VehicleParams& p, const State& x, const Input& u) {
  check_domain(x, u);
  return state_derivative_t<double>(p, x, u);
}

Linearization linearize(const VehicleParams& p, const State& x, const Input& u) {
  check_domain(x, u);
  StateT<Dual> xd;
  InputT<Dual> ud;
  for (int i = 0; i < kNumStates; ++i) {
    xd(i) = Dual(x(i), kNumVars, i);
  }
  for (int j = 0; j < kNumInputs; ++j) {
    ud(j) = Dual(u(j), kNumVars, kNumStates + j);
  }
  const StateT<Dual> f = state_derivative_t<Dual>(p, xd, ud);
  Linearization lin;
  for (int i = 0; i < kNumStates; ++i) {
    lin.x_dot(i) = f(i).value();
    lin.A.row(i) = f(i).derivatives().head<kNumStates>().transpose();
    lin.B.row(i) = f(i).derivatives().tail<kNumInputs>().transpose();
  }
  return lin;
}

}  // namespace fahv::model
