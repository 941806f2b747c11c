#include "fahv/model/vehicle_model.hpp"

#include <gtest/gtest.h>

#include <random>

namespace fahv::model {
namespace {

VehicleParams nominal() {
  return load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
}

// The paper's Table 1 point (Hu et al. 2012), elastic coordinates at their static deflection.
std::pair<State, Input> table1_point(const VehicleParams& p) {
  State x = State::Zero();
  x(kH) = 85000.0;
  x(kV) = 7702.0808;
  x(kAlpha) = 1.5153 * kDegToRad;
  x(kTheta) = 1.5153 * kDegToRad;
  const Input u(0.2514, 11.4635 * kDegToRad);
  const Forces f = forces(p, x, u);
  x(kEta1) = f.N1 / (p.omega1 * p.omega1);
  x(kEta2) = f.N2 / (p.omega2 * p.omega2);
  return {x, u};
}

void expect_rel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_NEAR(actual, expected, std::abs(expected) * rel) << what;
}

TEST(VehicleModel, ForcesAtTable1PointMatchThePaper) {
  const VehicleParams p = nominal();
  const auto [x, u] = table1_point(p);
  const Forces f = forces(p, x, u);
  expect_rel(f.qbar, 2000.0, 1e-3, "qbar psf");
  expect_rel(f.thrust, 1665.1, 1e-3, "T lbf/ft");
  expect_rel(f.lift, 8754.8, 1e-3, "L lbf/ft");
  expect_rel(f.drag, 1560.0, 1e-3, "D lbf/ft");
  expect_rel(f.moment, 9630.5, 1e-3, "M lbf*ft/ft");
}

TEST(VehicleModel, Table1PointIsNotAnEquilibriumAsMethodStates) {
  // method.md §3: V_dot = +0.348 ft/s^2 and Q_dot = +0.0193 rad/s^2 there.
  const VehicleParams p = nominal();
  const auto [x, u] = table1_point(p);
  const State xd = state_derivative(p, x, u);
  EXPECT_NEAR(xd(kV), 0.348, 0.002);
  EXPECT_NEAR(xd(kQ), 0.0193, 0.0002);
  EXPECT_NEAR(xd(kH), 0.0, 1e-9);        // level flight: gamma = 0
  EXPECT_NEAR(xd(kEta1Dot), 0.0, 1e-9);  // static deflection
  EXPECT_NEAR(xd(kEta2Dot), 0.0, 1e-9);
}

struct Entry {
  int row, col;  // 1-based, as printed in the paper (Eq. 26)
  double value;
};

TEST(VehicleModel, JacobianMatchesThePaperPrintedEntries) {
  const VehicleParams p = nominal();
  const auto [x, u] = table1_point(p);
  const Linearization lin = linearize(p, x, u);
  const Entry a_entries[] = {{1, 3, -7702.08}, {1, 4, 7702.08}, {2, 1, 2.433e-4}, {2, 2, -1.349e-3},
                             {2, 3, 20.95},    {2, 4, -31.92},  {3, 1, 1.769e-7}, {3, 2, -1.027e-6},
                             {3, 3, -0.06961}, {3, 5, 1.0},     {5, 1, 3.964e-7}, {5, 2, -2.199e-6},
                             {5, 3, 2.946},    {7, 3, 4648.0},  {7, 6, -272.25},  {7, 7, -0.66},
                             {9, 3, 2598.0},   {9, 8, -400.0},  {9, 9, -0.8}};
  for (const auto& e : a_entries) {
    expect_rel(lin.A(e.row - 1, e.col - 1), e.value, 0.015,
               "A(" + std::to_string(e.row) + "," + std::to_string(e.col) + ")");
  }
  const Entry b_entries[] = {{2, 1, 24.42},  {2, 2, -37.2},  {3, 1, -8.384e-5}, {3, 2, -0.01122},
                             {5, 1, 0.1226}, {5, 2, -1.491}, {9, 2, -1247.0}};
  for (const auto& e : b_entries) {
    expect_rel(lin.B(e.row - 1, e.col - 1), e.value, 0.015,
               "B(" + std::to_string(e.row) + "," + std::to_string(e.col) + ")");
  }
}

TEST(VehicleModel, LinearizationValueEqualsStateDerivative) {
  const VehicleParams p = nominal();
  const auto [x, u] = table1_point(p);
  const Linearization lin = linearize(p, x, u);
  const State xd = state_derivative(p, x, u);
  for (int i = 0; i < kNumStates; ++i) EXPECT_EQ(lin.x_dot(i), xd(i)) << i;
}

// Central differences with a step scaled to each variable; compared entry by
// entry relative to the column's scale (the entries span ten decades).
TEST(VehicleModel, JacobiansMatchCentralFiniteDifferencesAcrossTheEnvelope) {
  std::mt19937 rng(20121);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (bool coupled : {false, true}) {
    VehicleParams p = nominal();
    if (coupled) {
      p.psi1 = 250.0;
      p.psi2 = -180.0;
    }
    for (int trial = 0; trial < 8; ++trial) {
      State x;
      x(kH) = 80000.0 + 20000.0 * uni(rng);
      x(kV) = 7000.0 + 3000.0 * uni(rng);
      x(kAlpha) = (-2.0 + 8.0 * uni(rng)) * kDegToRad;
      x(kTheta) = x(kAlpha) + (-3.0 + 6.0 * uni(rng)) * kDegToRad;
      x(kQ) = (-2.0 + 4.0 * uni(rng)) * kDegToRad;
      x(kEta1) = 0.5 + 1.5 * uni(rng);
      x(kEta1Dot) = -1.0 + 2.0 * uni(rng);
      x(kEta2) = 0.5 + 1.5 * uni(rng);
      x(kEta2Dot) = -1.0 + 2.0 * uni(rng);
      const Input u(0.05 + 0.5 * uni(rng), (-5.0 + 25.0 * uni(rng)) * kDegToRad);
      const Linearization lin = linearize(p, x, u);

      Eigen::Matrix<double, kNumStates, kNumStates + kNumInputs> J;
      J << lin.A, lin.B;
      Eigen::Matrix<double, kNumStates + kNumInputs, 1> z;
      z << x, u;
      for (int j = 0; j < z.size(); ++j) {
        const double step = 1e-5 * std::max(1.0, std::abs(z(j)));
        auto zp = z, zm = z;
        zp(j) += step;
        zm(j) -= step;
        const State fp = state_derivative(p, zp.head<kNumStates>(), zp.tail<kNumInputs>());
        const State fm = state_derivative(p, zm.head<kNumStates>(), zm.tail<kNumInputs>());
        const State fd = (fp - fm) / (2.0 * step);
        for (int i = 0; i < kNumStates; ++i) {
          // Relative 1e-6, with an absolute floor for entries that vanish.
          const double scale = std::max(std::abs(J(i, j)), 1e-6 * J.row(i).cwiseAbs().maxCoeff());
          EXPECT_NEAR(fd(i), J(i, j), 1e-6 * std::max(scale, 1e-12))
              << "entry (" << i + 1 << "," << j + 1 << ") trial " << trial
              << (coupled ? " coupled" : " decoupled");
        }
      }
    }
  }
}

TEST(VehicleModel, CoupledSolutionSatisfiesTheOriginalEquations) {
  VehicleParams p = nominal();
  p.psi1 = 3.0e4;  // strong coupling so the check is not trivial
  p.psi2 = -2.0e4;
  auto [x, u] = table1_point(p);
  x(kEta1Dot) = 0.3;
  x(kEta2Dot) = -0.2;
  x(kEta1) += 0.1;
  const State xd = state_derivative(p, x, u);
  const Forces f = forces(p, x, u);
  const double Qd = xd(kQ), e1 = xd(kEta1Dot), e2 = xd(kEta2Dot);
  const double k1 = 1.0 + p.psi1 * p.psi1 / p.Iyy, k2 = 1.0 + p.psi2 * p.psi2 / p.Iyy;
  // Eq. 1, rows 5-7, each residual scaled by the size of its terms.
  const double res_q = p.Iyy * Qd - (f.moment + p.psi1 * e1 + p.psi2 * e2);
  const double res_1 =
      k1 * e1 - (-2 * p.zeta1 * p.omega1 * x(kEta1Dot) - p.omega1 * p.omega1 * x(kEta1) + f.N1 -
                 p.psi1 * f.moment / p.Iyy - p.psi1 * p.psi2 * e2 / p.Iyy);
  const double res_2 =
      k2 * e2 - (-2 * p.zeta2 * p.omega2 * x(kEta2Dot) - p.omega2 * p.omega2 * x(kEta2) + f.N2 -
                 p.psi2 * f.moment / p.Iyy - p.psi2 * p.psi1 * e1 / p.Iyy);
  EXPECT_LT(std::abs(res_q) / std::abs(f.moment), 1e-10);
  EXPECT_LT(std::abs(res_1) / (p.omega1 * p.omega1 * std::abs(x(kEta1))), 1e-10);
  EXPECT_LT(std::abs(res_2) / (p.omega2 * p.omega2 * std::abs(x(kEta2))), 1e-10);
  // And the coupling really changes the answer.
  VehicleParams p0 = p;
  p0.psi1 = p0.psi2 = 0.0;
  EXPECT_GT(std::abs(state_derivative(p0, x, u)(kEta1Dot) - e1), 1e-3);
}

TEST(VehicleModel, OutOfDomainIsAnErrorThatReportsTheState) {
  const VehicleParams p = nominal();
  auto [x, u] = table1_point(p);
  State bad = x;
  bad(kV) = 0.0;
  try {
    state_derivative(p, bad, u);
    FAIL() << "expected ModelDomainError";
  } catch (const ModelDomainError& e) {
    EXPECT_NE(std::string(e.what()).find("V <= 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("h = 85000"), std::string::npos) << e.what();
  }
  bad = x;
  bad(kAlpha) = std::nan("");
  EXPECT_THROW(state_derivative(p, bad, u), ModelDomainError);
  EXPECT_THROW(linearize(p, bad, u), ModelDomainError);
  Input ubad = u;
  ubad(kDeltaE) = HUGE_VAL;
  try {
    forces(p, x, ubad);
    FAIL() << "expected ModelDomainError";
  } catch (const ModelDomainError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("delta_e = inf"), std::string::npos) << e.what();
  }
}

TEST(VehicleModel, UndampedElasticModeConservesEnergyUnderRk4) {
  // Physics check: with zeta = 0 and constant forcing, the mode energy about
  // its static deflection is conserved (RK4 with a small step, 5 periods).
  VehicleParams p = nominal();
  p.zeta1 = 0.0;
  auto [x, u] = table1_point(p);
  x(kEta1) += 0.2;
  const double eta_s = forces(p, x, u).N1 / (p.omega1 * p.omega1);
  auto energy = [&](const State& s) {
    const double d = s(kEta1) - eta_s;
    return 0.5 * s(kEta1Dot) * s(kEta1Dot) + 0.5 * p.omega1 * p.omega1 * d * d;
  };
  // Freeze the rigid body (only the elastic rows move) by zeroing their rates.
  auto rhs = [&](const State& s) {
    State d = state_derivative(p, s, u);
    d.head<5>().setZero();
    d.tail<2>().setZero();
    return d;
  };
  const double e0 = energy(x);
  const double dt = 1e-4;
  for (int k = 0; k < static_cast<int>(5 * 2 * M_PI / p.omega1 / dt); ++k) {
    const State k1 = rhs(x), k2 = rhs(x + 0.5 * dt * k1), k3 = rhs(x + 0.5 * dt * k2),
                k4 = rhs(x + dt * k3);
    x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_NEAR(energy(x), e0, 1e-9 * e0);
}

}  // namespace
}  // namespace fahv::model
