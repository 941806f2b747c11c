#include "fahv/sim/erk_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "fahv/sim/arkode_erk_integrator.hpp"
#include "fahv/sim/plant_integrator.hpp"

namespace fahv::sim {
namespace {

using namespace fahv::model;

struct Point {
  State x;
  Input u;
};

Point table1(const VehicleParams& p) {
  Point pt;
  pt.x = State::Zero();
  pt.x(kH) = 85000.0;
  pt.x(kV) = 7702.0808;
  pt.x(kAlpha) = pt.x(kTheta) = 1.5153 * kDegToRad;
  pt.u = Input(0.2514, 11.4635 * kDegToRad);
  const Forces f = forces(p, pt.x, pt.u);
  pt.x(kEta1) = f.N1 / (p.omega1 * p.omega1);
  pt.x(kEta2) = f.N2 / (p.omega2 * p.omega2);
  return pt;
}

// 0.5 s of 1 ms periods with an input that jumps every period, as in a flight.
State fly(Integrator& integ, const Point& pt) {
  integ.reset(0.0, pt.x);
  for (int k = 0; k < 500; ++k) {
    Input uk = pt.u;
    uk(kDeltaE) += 0.01 * std::sin(0.05 * k);
    uk(kPhi) += 0.02 * std::cos(0.03 * k);
    integ.advance(uk, (k + 1) * 1e-3);
  }
  return integ.state();
}

TEST(ErkIntegrator, AgreesWithCvodeAtTightTolerance) {
  const VehicleParams p = load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
  const Point pt = table1(p);
  Disturbance d;
  d.enabled = true;  // the time-dependent term too
  d.terms[kV].amplitude_si = 5.0;
  d.terms[kV].omega_rad_s = 1.0;
  d.terms[kV].waveform = DisturbanceTerm::Waveform::kCos;
  CvodeSettings tight;
  tight.rtol = 1e-12;
  tight.atol = State::Constant(1e-14);
  tight.atol(kH) = 1e-10;
  PlantIntegrator cvode(p, d, tight);
  ErkIntegrator erk(p, d, ErkSettings{2});
  const State a = fly(cvode, pt), b = fly(erk, pt);
  EXPECT_NEAR(b(kH), a(kH), 1e-6);  // ft
  EXPECT_NEAR(b(kV), a(kV), 1e-8);  // ft/s
  for (int i = 0; i < kNumStates; ++i) {
    EXPECT_NEAR(b(i), a(i), 1e-8 * std::max(1.0, std::abs(a(i)))) << kStateNames[i];
  }
  EXPECT_EQ(erk.stats().steps, 1000);
  EXPECT_EQ(erk.stats().rhs_evals, 4000);
}

TEST(ErkIntegrator, ConvergesWithOrderFour) {
  const VehicleParams p = load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
  const Point pt = table1(p);
  // One long period (no input jumps) so the step error dominates rounding.
  auto run = [&](int n) {
    ErkIntegrator e(p, Disturbance{}, ErkSettings{n});
    e.reset(0.0, pt.x);
    return State(e.advance(pt.u, 0.4));
  };
  const State ref = run(4096);
  const double e1 = (run(8) - ref).cwiseAbs()(kEta1Dot);
  const double e2 = (run(16) - ref).cwiseAbs()(kEta1Dot);
  const double order = std::log2(e1 / e2);
  EXPECT_GT(order, 3.7) << "errors " << e1 << " " << e2;
  EXPECT_LT(order, 4.3) << "errors " << e1 << " " << e2;
}

// Zero sub-steps, time going backwards and a point outside the model's domain.
void expect_rejections(
    const std::function<std::unique_ptr<Integrator>(const VehicleParams&, int)>& make) {
  const VehicleParams p = load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
  EXPECT_THROW(make(p, 0), IntegrationError);
  const auto e = make(p, 2);
  const Point pt = table1(p);
  e->reset(1.0, pt.x);
  EXPECT_THROW(e->advance(pt.u, 1.0), IntegrationError);
  State bad = pt.x;
  bad(kV) = -1.0;
  e->reset(0.0, bad);
  EXPECT_THROW(e->advance(pt.u, 1e-3), ModelDomainError);
}

TEST(ErkIntegrator, RejectsZeroSubstepsAndTimeGoingBackwards) {
  expect_rejections([](const VehicleParams& p, int n) -> std::unique_ptr<Integrator> {
    return std::make_unique<ErkIntegrator>(p, Disturbance{}, ErkSettings{n});
  });
}

// ARKODE's ERKStep with the same tableau and step: the same method, so the two
// agree to rounding (not bit for bit: ARKODE sums the stages in its own order).
TEST(ArkodeErkIntegrator, AgreesWithTheEigenRk4ToRounding) {
  const VehicleParams p = load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
  const Point pt = table1(p);
  Disturbance d;
  d.enabled = true;
  d.terms[kV].amplitude_si = 5.0;
  d.terms[kV].omega_rad_s = 1.0;
  for (const int n : {1, 2}) {
    ArkodeErkIntegrator ark(p, d, ErkSettings{n});
    ErkIntegrator erk(p, d, ErkSettings{n});
    const State a = fly(ark, pt), b = fly(erk, pt);
    for (int i = 0; i < kNumStates; ++i) {
      EXPECT_NEAR(a(i), b(i), 1e-12 * std::max(1.0, std::abs(b(i))))
          << kStateNames[i] << " (substeps " << n << ")";
    }
    // Four fresh stages per sub-step: nothing reused across the input jumps.
    EXPECT_EQ(ark.stats().steps, 500 * n);
    EXPECT_EQ(ark.stats().rhs_evals, 4 * 500 * n);
  }
}

TEST(ArkodeErkIntegrator, RejectsZeroSubstepsTimeGoingBackwardsAndBadPoints) {
  expect_rejections([](const VehicleParams& p, int n) -> std::unique_ptr<Integrator> {
    return std::make_unique<ArkodeErkIntegrator>(p, Disturbance{}, ErkSettings{n});
  });
}

TEST(ErkIntegrator, MadeByNameThroughTheInterface) {
  const VehicleParams p = load_vehicle_params(FAHV_CONFIG_DIR "/vehicle.yaml");
  IntegratorSettings s;
  s.kind = IntegratorKind::kErk;
  EXPECT_NE(dynamic_cast<ErkIntegrator*>(make_integrator(p, Disturbance{}, s).get()), nullptr);
  s.kind = IntegratorKind::kCvode;
  EXPECT_NE(dynamic_cast<PlantIntegrator*>(make_integrator(p, Disturbance{}, s).get()), nullptr);
  s.kind = IntegratorKind::kArkodeErk;
  EXPECT_NE(dynamic_cast<ArkodeErkIntegrator*>(make_integrator(p, Disturbance{}, s).get()),
            nullptr);
  for (const auto& name : integrator_names()) {
    ASSERT_TRUE(parse_integrator(name).has_value()) << name;
    EXPECT_EQ(to_string(*parse_integrator(name)), name);
  }
  EXPECT_FALSE(parse_integrator("rk45").has_value());
}

}  // namespace
}  // namespace fahv::sim
