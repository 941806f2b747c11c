// The gains file checked by its mathematics (gains_check.hpp), on the gains of
// a real synthesis: the synthesis' own file passes every relation by a wide
// margin, and a file with one significant digit of one entry changed and its
// content digest recomputed (so that only the mathematics can catch it) is
// refused, naming the file and the relation.
#include "fahv/gains/gains_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>

#include "fahv/config/param_reader.hpp"
#include "synthesis_fixture.hpp"

namespace fahv::gains {
namespace {

namespace syn = fahv::synthesis;

// v with its significant digit number `position` (1 = the leading one)
// changed, d -> d + 1 (9 -> 8), as a person editing the %.17g text would:
// 0.0123... -> 0.0223... (position 1), 0.012346... (position 5).
double change_digit(double v, int position = 1) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.16e", v);  // [-]d.dddd (17 digits) e[+-]xx
  char* d = buf + (buf[0] == '-' ? 1 : 0) + (position == 1 ? 0 : position);
  *d = *d == '9' ? '8' : static_cast<char>(*d + 1);
  return std::strtod(buf, nullptr);
}
double change_leading_digit(double v) {
  return change_digit(v, 1);
}

// The first failing relation ("key: relation"), or "".
std::string first_failure(const Gains& g) {
  for (const Relation& r : measure_relations(g))
    if (!r.passed()) return r.key + ": " + r.relation;
  return "";
}

TEST(GainsCheck, TheSynthesisOwnGainsPassEveryRelationByAWideMargin) {
  const Gains& g = syn::test::nominal().gains;
  const auto relations = measure_relations(g);
  EXPECT_EQ(relations.size(), 24u);  // 13 of the core design, 11 of asmc_integral
  for (const Relation& r : relations) {
    std::printf("  %-26s %-62s %-55s %12.3e (tolerance %s %.0e)\n", r.key.c_str(),
                r.relation.c_str(), r.measure.c_str(), r.value, r.at_most ? "<=" : "<", r.bound);
    EXPECT_TRUE(r.passed()) << r.key << ": " << r.relation << " = " << r.value;
    if (r.key.ends_with("r")) continue;  // r / r_margin = the design's fraction (0.5)
    if (r.bound > 0.0)                   // residuals: at least 100 times inside the tolerance
      EXPECT_LT(r.value, 1e-2 * r.bound) << r.key << ": " << r.relation;
    else  // sign conditions: far on the right side
      EXPECT_LT(r.value, 1e3 * r.bound) << r.key << ": " << r.relation;
  }
  EXPECT_NO_THROW(check_relations(g, "gains.yaml"));
}

// Every matrix entry whose leading digit a person could change: all entries
// of each class, one at a time, in memory (the file-level test is below).
struct EntryClass {
  std::string name;
  std::function<Eigen::Ref<Eigen::MatrixXd>(Gains&)> matrix;
};

template <typename M>
Eigen::Ref<Eigen::MatrixXd> ref(M& m) {
  return Eigen::Ref<Eigen::MatrixXd>(m);
}

std::vector<EntryClass> entry_classes() {
  return {
      {"A", [](Gains& g) { return ref(g.A); }},
      {"B", [](Gains& g) { return ref(g.B); }},
      {"C", [](Gains& g) { return ref(g.C); }},
      {"M", [](Gains& g) { return ref(g.M); }},
      {"G", [](Gains& g) { return ref(g.G); }},
      {"Am", [](Gains& g) { return ref(g.Am); }},
      {"Bm", [](Gains& g) { return ref(g.Bm); }},
      {"P", [](Gains& g) { return ref(g.P); }},
      {"S", [](Gains& g) { return ref(g.S); }},
      {"SB_inv", [](Gains& g) { return ref(g.SB_inv); }},
      {"SB_inv_S_Am", [](Gains& g) { return ref(g.SB_inv_S_Am); }},
      {"state_scale", [](Gains& g) { return ref(g.state_scale); }},
      {"asmc_integral.K", [](Gains& g) { return ref(g.integral->K); }},
      {"asmc_integral.Am", [](Gains& g) { return ref(g.integral->Am); }},
      {"asmc_integral.P", [](Gains& g) { return ref(g.integral->P); }},
      {"asmc_integral.S", [](Gains& g) { return ref(g.integral->S); }},
      {"asmc_integral.SB_inv", [](Gains& g) { return ref(g.integral->SB_inv); }},
      {"asmc_integral.SB_inv_S_Am", [](Gains& g) { return ref(g.integral->SB_inv_S_Am); }},
      {"asmc_integral.integral_scale", [](Gains& g) { return ref(g.integral->integral_scale); }},
  };
}

// The leading digit (a change of 10-100 % of the entry) and the sixth (1e-5
// .. 1e-4 of it): both far above the round-off the tolerances allow.
class OneDigit : public ::testing::TestWithParam<int> {};

TEST_P(OneDigit, EveryNonZeroEntryWithOneDigitChangedFailsARelation) {
  const int position = GetParam();
  const Gains& nominal = syn::test::nominal().gains;
  ASSERT_TRUE(nominal.integral.has_value());
  int tried = 0, caught = 0;
  for (const EntryClass& c : entry_classes()) {
    Gains probe = nominal;
    const Eigen::Index n = c.matrix(probe).size();
    for (Eigen::Index k = 0; k < n; ++k) {
      Gains h = nominal;
      double& v = c.matrix(h).data()[k];
      const double before = v;
      if (v == 0.0) continue;  // a structural zero: no digit to change
      v = change_digit(v, position);
      ++tried;
      const std::string why = first_failure(h);
      if (!why.empty()) ++caught;
      EXPECT_NE(why, "") << c.name << " entry " << k << " (column-major) = " << before << " -> "
                         << v;
    }
  }
  std::printf("significant digit %d changed: %d entries tried, %d refused\n", position, tried,
              caught);
  EXPECT_EQ(caught, tried);
}
INSTANTIATE_TEST_SUITE_P(Digit, OneDigit, ::testing::Values(1, 6));

// The attack of issue 26: one digit of a file changed and its content_sha256
// recomputed. Through the file (write_gains hashes what it writes), for the
// largest entry of each class: read_gains refuses it, naming the file, the key
// and the relation that fails.
TEST(GainsCheck, AFileEditedAndReHashedIsRefusedNamingTheRelation) {
  const Gains& nominal = syn::test::nominal().gains;
  const auto dir = syn::test::temp_dir("rehashed");
  const auto file = dir / "gains.yaml";
  write_gains(nominal, file);
  EXPECT_NO_THROW(read_gains(file));  // the untouched file
  const std::map<std::string, std::string> expected = {
      {"A", "A - Am = B M"},
      {"B", "A - Am = B M"},
      {"C", "G = -(C Am^-1 B)^-1"},
      {"M", "A - Am = B M"},
      {"G", "Bm = B G"},
      {"Am", "A - Am = B M"},
      {"Bm", "Bm = B G"},
      {"P", "S = B^T P^-1"},  // the largest entry is on the diagonal
      {"S", "S = B^T P^-1"},
      {"SB_inv", "SB_inv = (S B)^-1"},
      {"SB_inv_S_Am", "SB_inv_S_Am = (S B)^-1 S Am"},
      {"state_scale", "S_norm = ||S diag(scale)||_2"},
      {"asmc_integral.K", "Am_a = Abar - Bbar K"},
      {"asmc_integral.Am", "Am_a = Abar - Bbar K"},
      {"asmc_integral.P", "S = B^T P^-1"},
      {"asmc_integral.S", "S = B^T P^-1"},
      {"asmc_integral.SB_inv", "SB_inv = (S B)^-1"},
      {"asmc_integral.SB_inv_S_Am", "SB_inv_S_Am = (S B)^-1 S Am"},
      {"asmc_integral.integral_scale", "S_norm = ||S diag(scale)||_2"},
  };
  for (const EntryClass& c : entry_classes()) {
    Gains g = nominal;
    auto m = c.matrix(g);
    Eigen::Index k = 0;
    m.cwiseAbs().reshaped().maxCoeff(&k);
    m.data()[k] = change_leading_digit(m.data()[k]);
    write_gains(g, file);  // a new content digest for the edited numbers
    try {
      read_gains(file);
      ADD_FAILURE() << c.name << ": a file with one digit changed was accepted";
    } catch (const config::ConfigError& e) {
      const std::string msg = e.what();
      const std::string prefix = c.name.starts_with("asmc_integral.") ? "asmc_integral." : "";
      const std::string& rel = expected.at(c.name);
      EXPECT_EQ(msg.rfind(file.string() + ": key '" + prefix, 0), 0u) << c.name << ": " << msg;
      EXPECT_NE(msg.find("': expected " + rel), std::string::npos) << c.name << ": " << msg;
      EXPECT_NE(msg.find("run synthesis_tool again"), std::string::npos) << msg;
    }
  }
  // P changed symmetrically (both P_ij and P_ji, an off-diagonal pair).
  Gains g = nominal;
  g.P(0, 1) = g.P(1, 0) = change_leading_digit(g.P(0, 1));
  EXPECT_NE(first_failure(g), "");
}

// One entry changed and every quantity derived from it recomputed, as the
// synthesis would: only Theorem 1 re-checked with the file's own P, mu, r can
// refuse it. r raised tenfold (with r_margin) is no longer certified.
TEST(GainsCheck, ACertificateForALargerBoundIsRefusedByTheLmi) {
  Gains g = syn::test::nominal().gains;
  g.r *= 10.0;
  g.r_margin *= 10.0;
  try {
    check_relations(g, "gains.yaml");
    FAIL() << "r = " << g.r << " accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gains.yaml: key 'P' = '"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(Theorem 1, Eq. 19) with the file's P, mu, r"),
              std::string::npos)
        << e.what();
  }
  Gains h = syn::test::nominal().gains;
  h.r = 1.01 * h.r_margin;
  EXPECT_NE(first_failure(h).find("r <= r_margin"), std::string::npos) << first_failure(h);
}

}  // namespace
}  // namespace fahv::gains
