#include <gtest/gtest.h>

#include <cmath>

#include "fahv/model/vehicle_model.hpp"
#include "synthesis_fixture.hpp"

namespace fahv::synthesis {
namespace {

using model::kDegToRad;

TEST(SynthesisTrim, ResidualBelowTolerance) {
  const TrimResult& t = test::nominal().trim;
  EXPECT_LT(t.residual_scaled, 1e-9);
  // Independent re-evaluation of the model at the reported trim.
  const model::VehicleParams p = model::load_vehicle_params(test::vehicle_file());
  const model::State xd = model::state_derivative(p, t.x, t.u);
  EXPECT_LT(xd.cwiseQuotient(test::nominal().design.state_scale).norm(), 1e-9);
  EXPECT_EQ(t.x(model::kQ), 0.0);
  EXPECT_EQ(t.x(model::kEta1Dot), 0.0);
  EXPECT_EQ(t.x(model::kEta2Dot), 0.0);
  EXPECT_EQ(t.x(model::kTheta), t.x(model::kAlpha));  // gamma = 0
}

TEST(SynthesisTrim, SolvedTrimIsNotTable1) {
  const TrimResult& t = test::nominal().trim;
  // method.md §3: near alpha ~ 1.6 deg, delta_e ~ 12.5 deg, Phi ~ 0.27.
  EXPECT_NEAR(t.x(model::kAlpha) / kDegToRad, 1.6, 0.1);
  EXPECT_NEAR(t.u(model::kDeltaE) / kDegToRad, 12.5, 0.5);
  EXPECT_NEAR(t.u(model::kPhi), 0.27, 0.02);
  // ...and clearly away from Table 1 (alpha 1.5153 deg, delta_e 11.4635 deg, Phi 0.2514).
  EXPECT_GT(std::abs(t.x(model::kAlpha) / kDegToRad - 1.5153), 0.02);
  EXPECT_GT(std::abs(t.u(model::kDeltaE) / kDegToRad - 11.4635), 0.2);
}

TEST(SynthesisTrim, Table1ResidualIsAsDocumented) {
  const Table1Point& tb = test::nominal().table1;
  // method.md §3: V_dot = +0.348 ft/s^2, Q_dot = +0.0193 rad/s^2 at Table 1.
  EXPECT_NEAR(tb.x_dot(model::kV), 0.348, 0.0005);
  EXPECT_NEAR(tb.x_dot(model::kQ), 0.0193, 0.00005);
  EXPECT_GT(tb.residual_scaled, 1.0);  // far from an equilibrium in scaled units
}

TEST(SynthesisTrim, RetrimAtAnotherConditionConverges) {
  const model::VehicleParams p = model::load_vehicle_params(test::vehicle_file());
  DesignConfig d = load_design_config(test::design_file());
  d.trim.h_ft = 90000.0;
  d.trim.V_ft_s = 8500.0;
  const TrimResult t = solve_trim(p, d.trim, d.state_scale);
  EXPECT_LT(t.residual_scaled, 1e-9);
  EXPECT_EQ(t.x(model::kH), 90000.0);
  EXPECT_EQ(t.x(model::kV), 8500.0);
}

TEST(SynthesisTrim, ClimbingTrimConverges) {
  const model::VehicleParams p = model::load_vehicle_params(test::vehicle_file());
  DesignConfig d = load_design_config(test::design_file());
  d.trim.gamma_rad = 1.0 * kDegToRad;
  const TrimResult t = solve_trim(p, d.trim, d.state_scale);
  EXPECT_LT(t.residual_scaled, 1e-9);
  EXPECT_NEAR(t.x(model::kTheta) - t.x(model::kAlpha), 1.0 * kDegToRad, 1e-15);
}

TEST(SynthesisTrim, ImpossibleBoundsFailClearly) {
  const model::VehicleParams p = model::load_vehicle_params(test::vehicle_file());
  DesignConfig d = load_design_config(test::design_file());
  d.trim.Phi_min = 0.01;
  d.trim.Phi_max = 0.05;  // far too little fuel for level flight
  d.trim.Phi0 = 0.03;
  EXPECT_THROW(solve_trim(p, d.trim, d.state_scale), std::runtime_error);
}

}  // namespace
}  // namespace fahv::synthesis
