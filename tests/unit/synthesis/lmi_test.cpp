#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>

#include "synthesis_fixture.hpp"

namespace fahv::synthesis {
namespace {

struct ScaledLmiData {
  model::StateMatrix Am_bar;
  model::InputMatrix B_sur;
};
ScaledLmiData scaled(const SynthesisReport& r) {
  const model::State& Dx = r.design.state_scale;
  return {Dx.cwiseInverse().asDiagonal() * r.ref.Am * Dx.asDiagonal(),
          Dx.cwiseInverse().asDiagonal() * r.sys.B};
}

TEST(SynthesisLmi, SolutionPassesVerification) {
  const SynthesisReport& r = test::nominal();
  EXPECT_TRUE(r.lmi.feasible);
  EXPECT_LT(r.lmi.check.max_eig_X, 0.0);
  EXPECT_LT(r.lmi.check.max_eig_lmi, 0.0);
  EXPECT_NEAR(r.lmi.check.min_eig_P, 1.0, 1e-9);  // normalized P_bar >= I
  // Independent check from the gains alone (physical P, scaled norm).
  const gains::Gains& g = r.gains;
  const model::StateMatrix Dinv = g.state_scale.cwiseInverse().asDiagonal();
  const model::StateMatrix P_bar = Dinv * g.P * Dinv;
  const LmiCheck c =
      verify_lmi(Dinv * g.Am * g.state_scale.asDiagonal(), Dinv * g.B, P_bar, g.mu, g.r);
  EXPECT_TRUE(c.passed) << c.diagnostic;
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<model::StateMatrix>(g.P).eigenvalues().minCoeff(), 0.0);
  // S = B^T P^-1 and (S B)^-1.
  EXPECT_LT((g.S * g.P - g.B.transpose()).norm() / g.B.norm(), 1e-9);
  EXPECT_LT((g.SB_inv * g.S * g.B - gains::InputSquare::Identity()).norm(), 1e-9);
}

TEST(SynthesisLmi, BisectionMarginIsTight) {
  const SynthesisReport& r = test::nominal();
  const auto [Am_bar, B_sur] = scaled(r);
  const double tol = r.design.lmi.feasibility_tolerance;
  const double rs = r.margin.r_margin;
  ASSERT_GT(rs, 0.0);
  EXPECT_TRUE(solve_lmi(Am_bar, B_sur, 0.99 * rs, tol).feasible);
  EXPECT_FALSE(solve_lmi(Am_bar, B_sur, 1.01 * rs, tol).feasible);
  EXPECT_DOUBLE_EQ(r.lmi.r, r.design.lmi.r_fraction * rs);
}

TEST(SynthesisLmi, FarAboveMarginIsInfeasibleAndWritesNoFile) {
  const SynthesisReport& r = test::nominal();
  const auto dir = test::temp_dir("infeasible");
  const auto design = dir / "design.yaml";
  const double r_bad = 100.0 * r.margin.r_margin;
  test::write_design(design, [&](YAML::Node& n) { n["lmi"]["r"] = r_bad; });
  const auto out = dir / "gains.yaml";
  std::ofstream(out) << "stale\n";  // an old file at the target must not survive
  SynthesisOptions o = test::nominal_options();
  o.design_file = design;
  try {
    synthesize_to_file(o, out);
    FAIL() << "expected SynthesisError";
  } catch (const SynthesisError& e) {
    EXPECT_EQ(e.stage(), "lmi");
    EXPECT_NE(std::string(e.what()).find("infeasible"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  for (const auto& f : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(f.path().filename(), "design.yaml") << "leftover " << f.path();
}

TEST(SynthesisLmi, VerificationNamesTheFailedConstraint) {
  const SynthesisReport& r = test::nominal();
  const auto [Am_bar, B_sur] = scaled(r);
  const LmiCheck c = verify_lmi(Am_bar, B_sur, -r.lmi.P_bar, r.lmi.mu, r.lmi.r);
  EXPECT_FALSE(c.passed);
  EXPECT_NE(c.diagnostic.find("P > 0"), std::string::npos) << c.diagnostic;
  const LmiCheck c2 = verify_lmi(Am_bar, B_sur, r.lmi.P_bar, r.lmi.mu, 10.0 * r.margin.r_margin);
  EXPECT_FALSE(c2.passed);
  EXPECT_NE(c2.diagnostic.find("max eig(X)"), std::string::npos) << c2.diagnostic;
}

}  // namespace
}  // namespace fahv::synthesis
