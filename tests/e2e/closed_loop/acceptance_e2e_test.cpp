// The acceptance figures of the closed loop (method.md §7) on short horizons,
// flown by the real node programs over Fast DDS. The 300 s figures are in the
// closing note and docs/closed_loop_study.md (same code, fahv_inprocess).
#include <gtest/gtest.h>

#include "fahv/app/exit_codes.hpp"
#include "lockstep_run.hpp"

namespace fahv::e2e {
namespace {

constexpr double kMaxEV = 5.0;    // ft/s, Case II bound
constexpr double kMaxEH = 200.0;  // ft, Case II bound

std::map<std::string, std::string> corner(double aero, double geometry) {
  std::map<std::string, std::string> r;
  for (const char* c : {"CL_alpha", "CL_delta_e", "CL_0", "CD_alpha2", "CD_alpha", "CD_delta_e2",
                        "CD_delta_e", "CD_0", "CM_alpha2", "CM_alpha", "CM_0", "c_e"}) {
    r["    " + std::string(c) + ": 1.0\n"] =
        "    " + std::string(c) + ": " + std::to_string(aero) + "\n";
  }
  r["    S: 1.0\n"] = "    S: " + std::to_string(geometry) + "\n";
  r["    cbar: 1.0\n"] = "    cbar: " + std::to_string(geometry) + "\n";
  return r;
}

struct Outcome {
  DistributedRun run;
  double e_V = 0, e_h = 0;
  std::string status;
};

Outcome fly(const std::string& tag, int domain, const std::vector<std::string>& args,
            const std::map<std::string, std::string>& replace = {}) {
  const auto dir = fresh_dir(tag);
  Outcome o;
  o.run = fly_distributed(dir, write_sim_config(dir, replace), domain, args);
  o.status = summary_string(o.run.summary_json, "status");
  o.e_V = summary_value(o.run.summary_json, "max_abs_e_V_ft_s");
  o.e_h = summary_value(o.run.summary_json, "max_abs_e_h_ft");
  std::printf("%s: status %s, max |e_V| = %.4f ft/s, max |e_h| = %.3f ft\n", tag.c_str(),
              o.status.c_str(), o.e_V, o.e_h);
  return o;
}

// The run finished (plant exit 0) with max |e_V| <= ev ft/s and max |e_h| <= eh ft.
void expect_finished_within(const Outcome& o, double ev, double eh) {
  ASSERT_EQ(o.run.plant_code, 0) << o.run.plant_log;
  EXPECT_EQ(o.status, "finished");
  EXPECT_LE(o.e_V, ev);
  EXPECT_LE(o.e_h, eh);
}

TEST(ClosedLoopAcceptance, AsmcHoldsCaseIINominalWithinTheBounds) {
  const auto o =
      fly("case2_asmc", 178, {"--case", "case2", "--controller", "asmc", "--horizon", "20"});
  expect_finished_within(o, kMaxEV, kMaxEH);
}

TEST(ClosedLoopAcceptance, BaselineLosesCaseIIWhereTheAsmcHoldsIt) {
  const auto o = fly("case2_baseline", 179,
                     {"--case", "case2", "--controller", "baseline", "--horizon", "20"});
  // The plant leaves the model's domain (|alpha| > 30 deg) or the errors exceed
  // the bounds many times over.
  const bool lost = o.status == "aborted" || o.e_V > 10 * kMaxEV || o.e_h > 10 * kMaxEH;
  EXPECT_TRUE(lost) << o.run.plant_log;
  if (o.status == "aborted") {
    EXPECT_EQ(o.run.plant_code, app::kExitRunAborted);
    EXPECT_NE(o.run.plant_log.find("|alpha|"), std::string::npos) << o.run.plant_log;
  }
}

TEST(ClosedLoopAcceptance, AsmcStaysBoundedAtTheUpperUncertaintyCorner) {
  const auto o = fly("corner_up", 180, {"--case", "case2", "--horizon", "15"}, corner(1.1, 1.05));
  expect_finished_within(o, 2 * kMaxEV, 2 * kMaxEH);
}

TEST(ClosedLoopAcceptance, AsmcStaysBoundedAtTheLowerUncertaintyCorner) {
  const auto o = fly("corner_low", 181, {"--case", "case2", "--horizon", "15"}, corner(0.9, 0.95));
  expect_finished_within(o, 2 * kMaxEV, 2 * kMaxEH);
}

TEST(ClosedLoopAcceptance, AsmcStaysBoundedUnderTheDisturbance) {
  const auto o = fly("disturbance", 182, {"--case", "case2", "--horizon", "15"},
                     {{"  disturbance:\n    enabled: false", "  disturbance:\n    enabled: true"}});
  expect_finished_within(o, 2 * kMaxEV, 2 * kMaxEH);
}

TEST(ClosedLoopAcceptance, AsmcFliesCaseIBounded) {
  const auto o = fly("case1_asmc", 183, {"--case", "case1", "--horizon", "15"});
  expect_finished_within(o, kMaxEV, 2 * kMaxEH);
}

}  // namespace
}  // namespace fahv::e2e
