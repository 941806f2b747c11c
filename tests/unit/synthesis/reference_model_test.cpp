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

TEST(SynthesisReferenceModel, LinearizationControllable) {
  const ControllabilityReport& c = test::nominal().ctrb;
  EXPECT_TRUE(c.stabilizable);
  EXPECT_TRUE(c.controllable);
  EXPECT_GE(c.num_unstable, 1);  // the rigid short-period mode of the open loop
}

}  // namespace
}  // namespace fahv::synthesis
