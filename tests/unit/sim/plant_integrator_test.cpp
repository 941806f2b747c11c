#include "fahv/sim/plant_integrator.hpp"

#include <gtest/gtest.h>

namespace fahv::sim {
namespace {

using namespace fahv::model;

VehicleParams nominal() {
  return load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
}

State table1_state(const VehicleParams& p, Input& u) {
  State x = State::Zero();
  x(kH) = 85000.0;
  x(kV) = 7702.0808;
  x(kAlpha) = x(kTheta) = 1.5153 * kDegToRad;
  u = Input(0.2514, 11.4635 * kDegToRad);
  const Forces f = forces(p, x, u);
  x(kEta1) = f.N1 / (p.omega1 * p.omega1);
  x(kEta2) = f.N2 / (p.omega2 * p.omega2);
  return x;
}

// Independent check: classical RK4 with a tiny fixed step on the same model.
State rk4(const VehicleParams& p, const Disturbance& d, State x, const Input& u, double t0,
          double t1, int n) {
  const double h = (t1 - t0) / n;
  auto f = [&](double t, const State& s) -> State {
    return state_derivative(p, s, u) + d.evaluate(t);
  };
  double t = t0;
  for (int i = 0; i < n; ++i) {
    const State k1 = f(t, x), k2 = f(t + h / 2, x + h / 2 * k1), k3 = f(t + h / 2, x + h / 2 * k2),
                k4 = f(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
  }
  return x;
}

TEST(PlantIntegrator, MatchesFineRk4OverManyControlPeriods) {
  const VehicleParams p = nominal();
  Input u = Input::Zero();
  const State x0 = table1_state(p, u);
  Disturbance d;
  CvodeSettings s;
  PlantIntegrator integ(p, d, s);
  integ.reset(0.0, x0);
  State x_ref = x0;
  for (int k = 0; k < 200; ++k) {  // 0.2 s in 1 ms periods, u varying per period
    Input uk = u;
    uk(kDeltaE) += 0.01 * std::sin(0.05 * k);
    const double t0 = k * 1e-3, t1 = (k + 1) * 1e-3;
    integ.advance(uk, t1);
    x_ref = rk4(p, d, x_ref, uk, t0, t1, 20);
  }
  const State x = integ.state();
  for (int i = 0; i < kNumStates; ++i) {
    EXPECT_NEAR(x(i), x_ref(i), 1e-6 * std::max(1.0, std::abs(x_ref(i))))
        << kStateNames[i] << " cvode " << x(i) << " rk4 " << x_ref(i);
  }
  EXPECT_GT(integ.stats().steps, 200);
  EXPECT_GT(integ.stats().jac_evals, 0);  // the exact Jacobian is used
}

TEST(PlantIntegrator, DisturbanceIsAddedToTheRates) {
  const VehicleParams p = nominal();
  Input u = Input::Zero();
  const State x0 = table1_state(p, u);
  Disturbance d;
  d.enabled = true;
  d.terms[kH].amplitude_si = 2.0;
  d.terms[kH].omega_rad_s = 1.0;
  d.terms[kH].waveform = DisturbanceTerm::Waveform::kSin;
  PlantIntegrator with(p, d, CvodeSettings{});
  PlantIntegrator without(p, Disturbance{}, CvodeSettings{});
  with.reset(0.0, x0);
  without.reset(0.0, x0);
  for (int k = 1; k <= 100; ++k) {
    with.advance(u, k * 1e-3);
    without.advance(u, k * 1e-3);
  }
  // h gains int_0^0.1 2 sin(t) dt = 2 (1 - cos 0.1) to first order (other states barely move).
  EXPECT_NEAR(with.state()(kH) - without.state()(kH), 2.0 * (1.0 - std::cos(0.1)), 1e-4);
}

TEST(PlantIntegrator, StartingOutsideTheDomainIsAnError) {
  const VehicleParams p = nominal();
  Input u = Input::Zero();
  State x0 = table1_state(p, u);
  x0(kV) = -1.0;
  PlantIntegrator integ(p, Disturbance{}, CvodeSettings{});
  integ.reset(0.0, x0);
  try {
    integ.advance(u, 1e-3);
    FAIL() << "expected ModelDomainError";
  } catch (const ModelDomainError& e) {
    EXPECT_NE(std::string(e.what()).find("V <= 0"), std::string::npos) << e.what();
  }
}

TEST(PlantIntegrator, ANonFiniteStateDuringTheStepIsAnIntegrationErrorWithTheState) {
  const VehicleParams p = nominal();
  Input u = Input::Zero();
  const State x0 = table1_state(p, u);
  Disturbance d;
  d.enabled = true;
  d.terms[kH].amplitude_si = std::nan("");  // poisons h during the step
  PlantIntegrator integ(p, d, CvodeSettings{});
  integ.reset(0.0, x0);
  try {
    integ.advance(u, 1e-3);
    FAIL() << "expected IntegrationError";
  } catch (const IntegrationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("integration from t = 0.000000 s to 0.001000 s failed"), std::string::npos)
        << msg;
  }
}

TEST(PlantIntegrator, RejectsTimeGoingBackwards) {
  const VehicleParams p = nominal();
  Input u = Input::Zero();
  PlantIntegrator integ(p, Disturbance{}, CvodeSettings{});
  integ.reset(1.0, table1_state(p, u));
  EXPECT_THROW(integ.advance(u, 0.5), IntegrationError);
}

}  // namespace
}  // namespace fahv::sim
