// Observers that do not keep up, against flights of the real launcher
// (scripts/fly.sh): a keep-all reader that never takes a sample (a paused
// `ros2 topic echo --qos-history keep_all`), a keep-all reader that spends
// 5 ms on each sample, and a keep-all reader stopped with SIGSTOP, all at once
// beside one that keeps up. The flight must finish with the trace of the same
// flight flown alone, the one that keeps up must get every sample, and the
// summary must name each slow reader (its process id) with what it missed,
// and not the one that kept up (nor the recorder, whose recording stays
// complete).
// DDS domains 168 (observed flight) and 169 (the same flight alone).
#include <gtest/gtest.h>
#include <signal.h>

#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "lockstep_run.hpp"
#include "probe_output.hpp"

namespace {

using namespace std::chrono_literals;
using fahv::e2e::fresh_dir;
using fahv::e2e::ProcessGroup;
using fahv::e2e::read_file;

constexpr const char* kHorizon = "30";  // s of simulated time: 30000 steps
constexpr std::uint64_t kSteps = 30000;

std::vector<std::string> probe(int domain, const std::string& name,
                               const std::vector<std::string>& options,
                               const std::vector<std::string>& topics) {
  std::vector<std::string> argv = {PROBE,   "--domain", std::to_string(domain), "--name",    name,
                                   "--ros", "humble",   "--keep-all",           "--timeout", "300"};
  argv.insert(argv.end(), options.begin(), options.end());
  // --wait-for holds step 0 until each has matched the three monitor topics.
  for (const char* m :
       {"rt/fahv/monitor/plant/state", "rt/fahv/monitor/reference", "rt/fahv/monitor/control"}) {
    argv.push_back("--watch");
    argv.push_back(m);
  }
  argv.insert(argv.end(), topics.begin(), topics.end());
  return argv;
}

// The "slow observer:" lines of the summary that name process `pid`.
std::vector<std::string> lines_naming(const std::string& summary, pid_t pid) {
  std::vector<std::string> out;
  const std::string tag = "process id, low 16 bits: " + std::to_string(pid & 0xffff) + ")";
  std::size_t at = 0;
  while (at < summary.size()) {
    const std::size_t end = summary.find('\n', at);
    const std::string line = summary.substr(at, end - at);
    if (line.find(tag) != std::string::npos) out.push_back(line);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return out;
}

long long missed_in(const std::string& line) {
  std::smatch m;
  const std::regex re("missed ([0-9]+) of ([0-9]+)");
  return std::regex_search(line, m, re) ? std::stoll(m[1]) : -1;
}

TEST(SlowObservers, LoseSamplesAndAreNamedButNeverHoldTheFlight) {
  const auto dir = fresh_dir("slow_observers");
  ProcessGroup g(dir);

  // The same flight alone, for its trace.
  const auto solo = g.start(
      "solo", fahv::e2e::fly_sh("case1", kHorizon, 169, dir / "solo", {"--trace", "--no-record"}));
  ASSERT_TRUE(g.wait_all(240s)) << g.log(solo);
  ASSERT_EQ(g.exit_code(solo), 0) << g.log(solo);

  const int domain = 168;
  const std::vector<std::string> state = {"rt/fahv/plant/state"};
  const auto stalled = g.start(
      "stalled", probe(domain, "stalled", {"--stall"}, {"rt/fahv/plant/state", "rt/fahv/control"}));
  const auto slow = g.start("slow5ms", probe(domain, "slow5ms", {"--work-us", "5000"}, state));
  const auto paused =
      g.start("paused", probe(domain, "paused", {}, {"rt/fahv/plant/state", "rt/fahv/reference"}));
  const auto fast = g.start("fast", probe(domain, "fast", {}, state));
  const auto fly = g.start(
      "fly", fahv::e2e::fly_sh("case1", kHorizon, domain, dir / "run",
                               {"--trace", "--wait-for", "stalled", "slow5ms", "paused", "fast"}));
  // Stop `paused` once the flight flies: at the plant's first progress line
  // (10 s of the 30 s flown).
  const auto plant_log = dir / "run" / "logs" / "plant_node.log";
  for (int i = 0; i < 2400 && read_file(plant_log).find("] t =") == std::string::npos; ++i)
    std::this_thread::sleep_for(25ms);
  g.kill(paused, SIGSTOP);

  for (int i = 0; i < 2400 && g.exit_code(fly) < 0; ++i) std::this_thread::sleep_for(100ms);
  ASSERT_GE(g.exit_code(fly), 0) << "the observed flight did not end:\n" << g.log(fly);
  const std::string fly_log = g.log(fly);
  EXPECT_EQ(g.exit_code(fly), 0) << fly_log;
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "FAILED")) << fly_log;
  EXPECT_TRUE(read_file(dir / "run" / "trace.csv") == read_file(dir / "solo" / "trace.csv"))
      << "the observed flight's trace differs from the same flight alone";

  // The one that kept up got every state, 0..kSteps.
  for (int i = 0; i < 200 && g.exit_code(fast) < 0; ++i) std::this_thread::sleep_for(50ms);
  ASSERT_EQ(g.exit_code(fast), 0) << g.log(fast);
  const auto got = fahv::e2e::steps_of(fahv::e2e::probe_result(g.log(fast))["topics"][state[0]]);
  ASSERT_EQ(got.size(), kSteps + 1) << "the observer that keeps up lost samples";
  for (std::uint64_t k = 0; k <= kSteps; ++k) ASSERT_EQ(got[k], k);

  const std::string summary = read_file(dir / "run" / "summary.txt");
  for (const auto& [name, i] : std::vector<std::pair<std::string, std::size_t>>{
           {"stalled", stalled}, {"slow5ms", slow}, {"paused", paused}}) {
    const auto lines = lines_naming(summary, g[i].pid());
    ASSERT_FALSE(lines.empty()) << name << " (pid " << g[i].pid() << ") is not named:\n" << summary;
    bool state = false;
    for (const auto& l : lines) {
      std::printf("[ measured ] %s: %s\n", name.c_str(), l.c_str());
      EXPECT_GT(missed_in(l), 0) << l;
      state = state || l.find("on rt/fahv/plant/state missed") != std::string::npos;
    }
    EXPECT_TRUE(state) << name << " is not named on rt/fahv/plant/state";
  }
  EXPECT_TRUE(lines_naming(summary, g[fast].pid()).empty()) << summary;
  EXPECT_EQ(summary.find("recorder_node"), std::string::npos) << summary;
  // The stalled reader also read the controller's topic: the controller names it.
  EXPECT_NE(summary.find("rt/fahv/control missed"), std::string::npos) << summary;
  g.kill(paused, SIGCONT);
}

}  // namespace
