#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "synthesis_fixture.hpp"

namespace fahv::synthesis {
namespace {

TEST(SynthesisReferenceModel, MatchingConditionsAtRoundOff) {
  const SynthesisReport& r = test::nominal();
  const gains::Gains& g = r.gains;
  EXPECT_LT((g.A - g.Am - g.B * g.M).norm() / g.A.norm(), 1e-14);
  EXPECT_LT((g.Bm - g.B * g.G).norm() / g.Bm.norm(), 1e-14);
}

TEST(SynthesisReferenceModel, AmIsHurwitz) {
  const Eigen::VectorXcd ev = test::nominal().gains.Am.eigenvalues();
  EXPECT_LT(ev.real().maxCoeff(), 0.0);
}

TEST(SynthesisReferenceModel, UnitSteadyStateGainFromRToY) {
  const gains::Gains& g = test::nominal().gains;
  const Eigen::Matrix2d dc = -(g.C * g.Am.fullPivLu().solve(g.Bm));
  EXPECT_LT((dc - Eigen::Matrix2d::Identity()).norm(), 1e-10);
}

TEST(SynthesisReferenceModel, RiccatiResidualSmall) {
  EXPECT_LT(test::nominal().ref.lqr.riccati_residual_rel, 1e-10);
}

// Heavy weights: SB02OD alone misses the 1e-10 residual (conditioning); the
// Newton refinement meets the unchanged check, and the result is the
// stabilizing solution (A - B K Hurwitz, X symmetric positive definite).
TEST(SynthesisReferenceModel, HeavyWeightsMeetTheResidualCheckAfterRefinement) {
  const SynthesisReport& r = test::nominal();
  for (const double factor : {0.1, 1.0}) {  // h 3e6 (SB02OD alone: 1.9e-9) and 3e7
    Eigen::VectorXd q = r.design.lqr_state_weight;
    q(model::kH) *= factor;
    q(model::kV) *= factor;
    const LqrResult l = solve_lqr(r.sys.A_bar, r.sys.B_bar, q.asDiagonal().toDenseMatrix(),
                                  r.design.lqr_input_weight.asDiagonal().toDenseMatrix());
    EXPECT_LT(l.riccati_residual_rel, 1e-10) << factor;
    EXPECT_LT(l.max_real_eig_closed, 0.0) << factor;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(l.X).eigenvalues().minCoeff(), 0.0)
        << factor;
    // Independent residual from X alone.
    const Eigen::MatrixXd& A = r.sys.A_bar;
    const Eigen::MatrixXd B = r.sys.B_bar;
    const Eigen::MatrixXd Rinv =
        r.design.lqr_input_weight.cwiseInverse().asDiagonal().toDenseMatrix();
    const Eigen::MatrixXd res = A.transpose() * l.X + l.X * A -
                                l.X * B * Rinv * B.transpose() * l.X +
                                Eigen::MatrixXd(q.asDiagonal());
    EXPECT_LT(res.norm() / (A.transpose() * l.X).norm(), 1e-9) << factor;
  }
  // The check keeps its meaning: far heavier weights are still refused.
  Eigen::VectorXd q = r.design.lqr_state_weight;
  q(model::kH) *= 300.0;
  q(model::kV) *= 300.0;
  EXPECT_THROW(solve_lqr(r.sys.A_bar, r.sys.B_bar, q.asDiagonal().toDenseMatrix(),
                         r.design.lqr_input_weight.asDiagonal().toDenseMatrix()),
               std::runtime_error);
}

TEST(SynthesisReferenceModel, LinearizationControllable) {
  const ControllabilityReport& c = test::nominal().ctrb;
  EXPECT_TRUE(c.stabilizable);
  EXPECT_TRUE(c.controllable);
  EXPECT_GE(c.num_unstable, 1);  // the rigid short-period mode of the open loop
}

}  // namespace
}  // namespace fahv::synthesis
