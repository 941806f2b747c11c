// The integral-augmented synthesis of asmc_integral: structure and matching of
// the augmented reference error model, Theorem 1 verified independently, the
// certified margin tight, refusal to write infeasible results, and integral
// action on the linear model (constant mismatch, zero steady V and h errors).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>

#include "fahv/control/asmc/asmc_controller.hpp"
#include "fahv/control/asmc_integral/asmc_integral_controller.hpp"
#include "synthesis_fixture.hpp"

namespace fahv::synthesis {
namespace {

constexpr int kNa = gains::kNumAugStates;

struct Scaled {
  gains::AugMatrix Am;
  gains::AugInputMatrix B;
};
Scaled scaled(const IntegralDesignResult& ir) {
  const gains::AugMatrix D = ir.scale.asDiagonal(), Dinv = ir.scale.cwiseInverse().asDiagonal();
  return {Dinv * ir.gains.Am * D, Dinv * ir.Bbar};
}

TEST(SynthesisIntegral, AugmentedModelAndMatching) {
  const SynthesisReport& r = test::nominal();
  ASSERT_TRUE(r.integral.has_value());
  const IntegralDesignResult& ir = *r.integral;
  const gains::IntegralGains& g = ir.gains;
  // Abar = [Am 0; C 0], Bbar = [B; 0].
  EXPECT_TRUE((ir.Abar.topLeftCorner<9, 9>() == r.ref.Am));
  EXPECT_TRUE((ir.Abar.bottomLeftCorner<2, 9>() == r.sys.C));
  EXPECT_TRUE(ir.Abar.rightCols<2>().isZero());
  EXPECT_TRUE((ir.Bbar.topRows<9>() == r.sys.B));
  EXPECT_TRUE(ir.Bbar.bottomRows<2>().isZero());
  // Matching Abar - Am_a = Bbar K (recomputed here), Am_a Hurwitz.
  EXPECT_LT((ir.Abar - g.Am - ir.Bbar * g.K).norm() / ir.Abar.norm(), 1e-12);
  EXPECT_LT(g.Am.eigenvalues().real().maxCoeff(), 0.0);
  EXPECT_LT(ir.lqr.riccati_residual_rel, 1e-10);
  // The law's linear part is the equivalent control on the surface.
  EXPECT_LT((g.K + g.SB_inv_S_Am - g.SB_inv * g.S * ir.Abar).norm() / g.K.norm(), 1e-8);
  EXPECT_LT(ir.max_real_eig_sliding, 0.0);
  EXPECT_EQ(ir.eig_sliding.size(), kNa - 2);
  // Checks recorded in the gains file.
  EXPECT_EQ(r.gains.checks.at("integral_matching_rel"), ir.matching_rel);
  EXPECT_TRUE(r.gains.integral.has_value());
}

TEST(SynthesisIntegral, Theorem1VerifiedFromTheGainsAlone) {
  const SynthesisReport& r = test::nominal();
  const IntegralDesignResult& ir = *r.integral;
  const gains::IntegralGains& g = *r.gains.integral;
  gains::AugVector scale;
  scale << r.gains.state_scale, g.integral_scale;
  const gains::AugMatrix Dinv = scale.cwiseInverse().asDiagonal();
  gains::AugInputMatrix Bbar = gains::AugInputMatrix::Zero();
  Bbar.topRows<9>() = r.gains.B;
  const LmiCheck c =
      verify_lmi(Dinv * g.Am * scale.asDiagonal(), Dinv * Bbar, Dinv * g.P * Dinv, g.mu, g.r);
  EXPECT_TRUE(c.passed) << c.diagnostic;
  EXPECT_LT(c.max_eig_X, 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<gains::AugMatrix>(g.P).eigenvalues().minCoeff(), 0.0);
  EXPECT_LT((g.S * g.P - Bbar.transpose()).norm() / Bbar.norm(), 1e-9);  // S = Bbar^T P^-1
  EXPECT_LT((g.SB_inv * g.S * Bbar - gains::InputSquare::Identity()).norm(), 1e-9);
  // At 10 r* the same P fails, naming X.
  const LmiCheck bad = verify_lmi(Dinv * g.Am * scale.asDiagonal(), Dinv * Bbar, Dinv * g.P * Dinv,
                                  g.mu, 10.0 * g.r_margin);
  EXPECT_FALSE(bad.passed);
  EXPECT_NE(bad.diagnostic.find("max eig(X)"), std::string::npos) << bad.diagnostic;
  EXPECT_TRUE(ir.margin.at_margin.check.passed);
}

TEST(SynthesisIntegral, CertifiedMarginIsTight) {
  const SynthesisReport& r = test::nominal();
  const IntegralDesignResult& ir = *r.integral;
  const auto [Am, B] = scaled(ir);
  const double tol = r.design.lmi.feasibility_tolerance;
  const double rs = ir.margin.r_margin;
  ASSERT_GT(rs, 0.0);
  EXPECT_TRUE(solve_lmi(Am, B, 0.99 * rs, tol).feasible);
  EXPECT_FALSE(solve_lmi(Am, B, 1.01 * rs, tol).feasible);
  EXPECT_LE(ir.margin.r_infeasible / rs - 1.0, r.design.lmi.bisection_relative_tolerance);
  EXPECT_DOUBLE_EQ(ir.gains.r, r.design.integral->lmi.r_fraction * rs);
}

TEST(SynthesisIntegral, InfeasibleRWritesNoFile) {
  const SynthesisReport& r = test::nominal();
  const auto dir = test::temp_dir("infeasible");
  const auto design = dir / "design.yaml";
  const double r_bad = 100.0 * r.integral->margin.r_margin;
  test::write_design(design, [&](YAML::Node& n) { n["asmc_integral"]["lmi"]["r"] = r_bad; });
  const auto out = dir / "gains.yaml";
  std::ofstream(out) << "stale\n";
  SynthesisOptions o = test::nominal_options();
  o.design_file = design;
  try {
    synthesize_to_file(o, out);
    FAIL() << "expected SynthesisError";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.stage(), "asmc_integral");
    EXPECT_NE(std::string(e.what()).find("infeasible"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(SynthesisIntegral, DesignSectionIsStrictAndOptional) {
  const auto bad = [](const std::function<void(YAML::Node&)>& edit) {
    return load_design_config(config::Section::from_string(test::design_text(edit), "design.yaml"));
  };
  EXPECT_THROW(bad([](YAML::Node& n) { n["asmc_integral"]["scaling"]["V_integral_ft"] = -1.0; }),
               config::ConfigError);
  EXPECT_THROW(bad([](YAML::Node& n) { n["asmc_integral"]["gain"] = 1.0; }), config::ConfigError);
  EXPECT_THROW(bad([](YAML::Node& n) { n["asmc_integral"]["lmi"]["r"] = YAML::Node(); }),
               config::ConfigError);
  EXPECT_FALSE(bad([](YAML::Node& n) { n.remove("asmc_integral"); }).integral.has_value());
}

// The linear model x_dot = A x + B u + d with a constant mismatch d (deviations
// from trim), r = 0 and xm = 0: the paper's law keeps a steady V and h error,
// asmc_integral drives both to zero.
Eigen::Vector2d steady_error(const std::string& which, const gains::Gains& g) {
  std::unique_ptr<control::Controller> c;
  if (which == "asmc")
    c = std::make_unique<control::AsmcController>();
  else
    c = std::make_unique<control::AsmcIntegralController>();
  control::ControllerSettings s;
  s.control_period_s = 1e-3;
  c->configure(g, s);
  model::State d = model::State::Zero();
  d(model::kV) = 0.05;  // ft/s^2
  d(model::kH) = 0.5;   // ft/s
  d(model::kQ) = 1e-4;  // rad/s^2
  model::State x = model::State::Zero();
  control::ControllerInput in;
  in.xm = g.x_trim;
  in.r = Eigen::Vector2d(g.x_trim(model::kV), g.x_trim(model::kH));
  const double dt = 1e-3;
  for (int k = 0; k < 400000; ++k) {  // 400 s
    in.x = g.x_trim + x;
    const model::Input u = c->compute(in).u - g.u_trim;
    // RK4 with u held.
    auto f = [&](const model::State& z) -> model::State { return g.A * z + g.B * u + d; };
    const model::State k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2),
                       k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return {x(model::kV), x(model::kH)};
}

TEST(SynthesisIntegral, IntegralActionRemovesTheSteadyError) {
  const gains::Gains& g = test::nominal().gains;
  const Eigen::Vector2d e_asmc = steady_error("asmc", g);
  const Eigen::Vector2d e_int = steady_error("asmc_integral", g);
  RecordProperty("asmc_e_h_ft", std::to_string(e_asmc(1)));
  RecordProperty("asmc_integral_e_h_ft", std::to_string(e_int(1)));
  EXPECT_GT(std::abs(e_asmc(1)), 1.0)
      << "the mismatch must leave a visible error without integrals";
  // What remains is the boundary-layer limit cycle of docs/closed_loop_study.md §7.2.
  EXPECT_LT(std::abs(e_int(1)), 0.1 * std::abs(e_asmc(1)));
  EXPECT_LT(std::abs(e_int(0)), 0.05);
}

}  // namespace
}  // namespace fahv::synthesis
