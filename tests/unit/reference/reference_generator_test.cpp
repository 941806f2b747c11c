#include "fahv/reference/reference_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fahv::reference {
namespace {

using namespace fahv::model;

VehicleParams nominal() {
  return load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
}

// A simple Hurwitz reference model: xm' = -xm + (V, h entries driven by r).
ReferenceModel test_model() {
  ReferenceModel m;
  m.x_trim = State::Zero();
  m.x_trim(kH) = 85000.0;
  m.x_trim(kV) = 7702.0808;
  m.u_trim = Input(0.27, 0.2);
  m.Am = -StateMatrix::Identity();
  m.Bm = InputMatrix::Zero();
  m.Bm(kV, 0) = 1.0;
  m.Bm(kH, 1) = 1.0;
  return m;
}

// Closed form step response of wn^2/(s^2 + 2 zeta wn s + wn^2), zeta < 1.
double step_response(double zeta, double wn, double t) {
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return 1.0 - std::exp(-zeta * wn * t) *
                   (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
}

TEST(ReferenceGenerator, Case2PrefilterMatchesTheClosedFormStepResponse) {
  ReferenceSettings s;
  s.which = Case::kCase2;
  const double dt = 1e-2;
  ReferenceGenerator g(test_model(), s, nominal(), dt);
  for (int k = 0; k < 6000; ++k) g.advance();  // 60 s
  const double t = g.sample().t;
  EXPECT_NEAR(t, 60.0, 1e-9);
  const double y = step_response(0.95, 0.03, t);
  EXPECT_NEAR(g.sample().r(1) - 85000.0, 10000.0 * y, 1e-6);
  EXPECT_NEAR(g.sample().r(0) - 7702.0808, 1000.0 * y, 1e-7);
  EXPECT_EQ(g.sample().command(0), 7702.0808 + 1000.0);
  EXPECT_EQ(g.sample().step, 6000u);
}

// Case II steps with the RK4 transition matrix; an RK4 written out here on the
// same equations (prefilter, Eq. 4) must agree to round-off over 20 s, with a
// coupled reference model, with one sub-step and with several.
TEST(ReferenceGenerator, Case2LinearStepIsRk4OnTheSameEquations) {
  ReferenceModel m = test_model();
  for (int i = 0; i < kNumStates; ++i)
    for (int j = 0; j < kNumStates; ++j) m.Am(i, j) += 0.05 * std::sin(1.0 + i + 3.0 * j);
  m.Bm(kAlpha, 0) = 0.3;
  m.Bm(kTheta, 1) = -0.2;
  for (const double dt : {1e-3, 0.7}) {
    ReferenceSettings s;
    s.which = Case::kCase2;
    ReferenceGenerator g(m, s, nominal(), dt);
    const int n = g.substeps();
    EXPECT_EQ(n >= 2, dt > 0.5) << dt;  // both paths: one sub-step and several
    const double wn = s.prefilter_omega_n_rad_s, zeta = s.prefilter_zeta;
    using Z = Eigen::Matrix<double, 4 + kNumStates, 1>;
    auto f = [&](const Z& z) {
      Z d;
      d(0) = z(1);
      d(1) = wn * wn * (s.case2_step_h_ft - z(0)) - 2.0 * zeta * wn * z(1);
      d(2) = z(3);
      d(3) = wn * wn * (s.case2_step_V_ft_s - z(2)) - 2.0 * zeta * wn * z(3);
      d.tail<kNumStates>() = m.Am * z.tail<kNumStates>() + m.Bm * Vector2(z(2), z(0));
      return d;
    };
    Z z = Z::Zero();
    const int steps = static_cast<int>(std::lround(20.0 / dt));
    for (int k = 0; k < steps; ++k) {
      const double h = dt / n;
      for (int i = 0; i < n; ++i) {
        const Z k1 = f(z), k2 = f(z + 0.5 * h * k1), k3 = f(z + 0.5 * h * k2), k4 = f(z + h * k3);
        z += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
      g.advance();
    }
    const auto& r = g.sample();
    EXPECT_NEAR(r.r(1) - m.x_trim(kH), z(0), 1e-9 * (1.0 + std::abs(z(0)))) << dt;
    EXPECT_NEAR(r.r(0) - m.x_trim(kV), z(2), 1e-9 * (1.0 + std::abs(z(2)))) << dt;
    for (int i = 0; i < kNumStates; ++i)
      EXPECT_NEAR(r.xm(i) - m.x_trim(i), z(4 + i), 1e-9 * (1.0 + std::abs(z(4 + i))))
          << "xm(" << i << "), dt " << dt;
  }
}

TEST(ReferenceGenerator, ReferenceModelFollowsItsInput) {
  ReferenceSettings s;
  s.which = Case::kCase2;
  ReferenceGenerator g(test_model(), s, nominal(), 0.01);
  for (int k = 0; k < 60000; ++k) g.advance();  // 600 s: prefilter settled
  // xm' = -xm + r at steady state: xm = r (deviation).
  EXPECT_NEAR(g.sample().xm(kH) - 85000.0, 10000.0, 1e-3);
  EXPECT_NEAR(g.sample().xm(kV) - 7702.0808, 1000.0, 1e-4);
}

TEST(ReferenceGenerator, Case1HoldsDynamicPressure) {
  ReferenceSettings s;
  s.which = Case::kCase1;
  const VehicleParams p = nominal();
  ReferenceGenerator g(test_model(), s, p, 0.01);
  for (int k = 0; k < 10000; ++k) {
    g.advance();
    const auto& r = g.sample();
    const double rho = p.rho0 * std::exp(-(r.r(1) - p.h0) / p.hs);
    ASSERT_NEAR(0.5 * rho * r.r(0) * r.r(0), 2000.0, 1e-8);
  }
  // method.md §7: V_ref ends near 9734 ft/s once h_ref reaches 95000 ft.
  EXPECT_NEAR(g.sample().command(0), 9734.0, 1.0);
  EXPECT_EQ(g.sample().command(1), 95000.0);
}

TEST(ReferenceGenerator, SubstepsFollowTheFastestEigenvalue) {
  ReferenceModel m = test_model();
  m.Am = -1000.0 * StateMatrix::Identity();
  ReferenceSettings s;
  ReferenceGenerator g(m, s, nominal(), 1e-3);
  EXPECT_EQ(g.substeps(), 2);  // |lambda| h = 1 -> two sub-steps of 0.5
}

}  // namespace
}  // namespace fahv::reference
