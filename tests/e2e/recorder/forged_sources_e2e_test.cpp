// The recorder checks its sources (issue 26, finding 4): during a real flight
// launched by scripts/fly.sh, a stranger publishes forged batch samples on the
// plant's batch feed (/fahv/_batch/plant/state, step 10^9 and up, one sample
// per message every 10 ms):
//   (a) a participant claiming the flight: the flight's id in its user data,
//       name plant_node, the flight's partitions (a second publisher);
//   (b) a participant of another flight id writing into this flight's
//       partition "fahv.ID";
//   (c) a writer in the wildcard partition "fahv.*", claiming the flight's id
//       and name (an eavesdropper reads both from discovery).
// Before, one such sample made the recorder drop every later real state. Now
// the recording holds every step of every feed exactly as a solo flight of the
// same case records it (the same CDR bytes, step by step), and the forger is
// reported once on the recorder's stderr and, with its count, in the
// recording's fahvsim_sources record. DDS domains 160 (solo) and 161-163.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "fahv/recording/cdr_fields.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "lockstep_run.hpp"

namespace fahv::e2e {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr const char* kHorizon = "20";  // s of simulated time: 20001 states
constexpr const char* kFlight = "forged";

// Per channel (ROS topic), the CDR bytes of each message in file order.
using Recording = std::map<std::string, std::vector<std::vector<std::byte>>>;

Recording read_recording(const fs::path& mcap) {
  recording::McapReader reader(mcap);
  std::map<std::uint16_t, std::string> topic_of;
  for (const auto& [id, ch] : reader.summary().channels) topic_of[id] = ch.topic;
  Recording out;
  reader.for_each_message([&](const recording::MessageView& m) {
    out[topic_of[m.channel_id]].emplace_back(m.data.begin(), m.data.end());
  });
  return out;
}

// The step (uint64 after the 8-byte stamp) of a fahvsim sample.
std::uint64_t step_of(const std::vector<std::byte>& cdr) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(cdr.at(4 + 8 + i)) << (8 * i);
  return v;
}

// Waits (at most 60 s) until the plant of the fly.sh run folder has printed a
// progress line: the flight is past start-up, its writers matched the recorder.
void wait_plant_progress(const fs::path& run) {
  const auto deadline = Clock::now() + 60s;
  while (Clock::now() < deadline &&
         read_file(run / "logs" / "plant_node.log").find("t =") == std::string::npos)
    std::this_thread::sleep_for(20ms);
}

// The solo flight's recording (once per test binary), DDS domain 160.
const Recording& solo_recording() {
  static const Recording rec = [] {
    const auto dir = fresh_dir("forged_solo");
    ProcessGroup g(dir);
    const auto fly =
        g.start("fly", fly_sh("case1", kHorizon, 160, dir / "run", {"--flight-id", kFlight}));
    if (!g.wait_all(180s) || g.exit_code(fly) != 0) {
      ADD_FAILURE() << "the solo flight failed:\n" << g.log(fly);
      return Recording{};
    }
    return read_recording(dir / "run" / "recording.mcap");
  }();
  return rec;
}

struct ForgeCase {
  const char* name;
  int domain;
  std::vector<std::string> args;  // of fahv_stray_participant --role batch-writer
  const char* reason;             // in the recorder's report
};

class ForgedBatchSamples : public ::testing::TestWithParam<ForgeCase> {};

TEST_P(ForgedBatchSamples, AreRefusedCountedAndReportedAndTheRecordingIsTheSoloFlights) {
  const ForgeCase& c = GetParam();
  const Recording& solo = solo_recording();
  ASSERT_FALSE(solo.empty());
  const auto dir = fresh_dir(std::string("forged_") + c.name);
  const fs::path run = dir / "run";
  ProcessGroup g(dir);  // kills and reaps fly.sh (its nodes stop with it) and the forger
  const auto fly =
      g.start("fly", fly_sh("case1", kHorizon, c.domain, run, {"--flight-id", kFlight}));
  wait_plant_progress(run);
  std::vector<std::string> argv = {bin("bin/fahv_stray_participant"), "--domain",
                                   std::to_string(c.domain), "--role", "batch-writer", "--step",
                                   "1000000000",
                                   // It stays until the flight is over: a
                                   // participant named plant_node that leaves
                                   // mid-flight ends the flight for its peers.
                                   "--duration", "600"};
  argv.insert(argv.end(), c.args.begin(), c.args.end());
  const auto forger = g.start("forger", argv);
  const auto code = g[fly].wait_for(180s);
  ASSERT_TRUE(code.has_value()) << "the flight did not end:\n" << g.log(fly);
  g.kill(forger, SIGTERM);
  ASSERT_TRUE(g[forger].wait_for(10s).has_value()) << g.log(forger);
  EXPECT_EQ(*code, 0) << g.log(fly);
  const std::string forger_log = g.log(forger);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(forger_log, m, std::regex(R"(published (\d+) matched (\d+))")))
      << forger_log;
  const long published = std::stol(m[1]);
  EXPECT_GT(published, 0) << "the forger published nothing while the flight flew:\n" << forger_log;
  EXPECT_GT(std::stol(m[2]), 0) << forger_log;

  // Every step of every feed, as the solo flight recorded it.
  const Recording forged = read_recording(run / "recording.mcap");
  for (const char* topic : {"/fahv/plant/state", "/fahv/reference", "/fahv/control", "/clock"}) {
    const auto& a = forged.at(topic);
    const auto& b = solo.at(topic);
    EXPECT_EQ(a.size(), b.size()) << topic;
    EXPECT_TRUE(a == b) << topic << ": the recording differs from the solo flight's";
    if (std::string(topic) == "/clock") continue;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (step_of(a[k]) != k) {
        ADD_FAILURE() << topic << ": message " << k << " has step " << step_of(a[k]);
        break;
      }
    }
  }
  EXPECT_EQ(forged.at("/fahv/plant/state").size(), 20001u);

  // Reported once on stderr, naming the forger's process.
  const std::string rec_log = read_file(run / "logs" / "recorder_node.log");
  const std::string pid = std::to_string(g[forger].pid());
  const std::regex note("refusing [^\\n]*/fahv/_batch/plant/state[^\\n]*pid " + pid + "\\)");
  const auto notes = std::distance(std::sregex_iterator(rec_log.begin(), rec_log.end(), note),
                                   std::sregex_iterator());
  EXPECT_EQ(notes, 1) << rec_log;
  EXPECT_NE(rec_log.find(c.reason), std::string::npos) << rec_log;

  // And in the recording, with its count.
  recording::McapReader reader(run / "recording.mcap");
  const recording::Metadata* sources =
      recording::find_metadata(reader.summary(), "fahvsim_sources");
  ASSERT_NE(sources, nullptr);
  long refused = -1;
  std::string line;
  for (const auto& [key, value] : sources->metadata) {
    if (key.rfind("source.", 0) == 0 && value.find("; pid=" + pid + ";") != std::string::npos) {
      line = value;
      std::smatch r;
      ASSERT_TRUE(std::regex_search(value, r, std::regex(R"(; refused=(\d+))"))) << value;
      refused = std::stol(r[1]);
    }
  }
  ASSERT_FALSE(line.empty()) << "no fahvsim_sources entry for pid " << pid;
  EXPECT_NE(line.find("topic=/fahv/_batch/plant/state;"), std::string::npos) << line;
  EXPECT_NE(line.find("; recorded=0;"), std::string::npos) << line;
  EXPECT_NE(line.find(c.reason), std::string::npos) << line;
  // What reached the recorder before it ended: the forger goes on after it.
  EXPECT_GT(refused, 0) << line;
  EXPECT_LE(refused, published) << line;
  EXPECT_EQ(sources->metadata.at("refused_samples"), std::to_string(refused));
  std::printf(
      "[ measured ] %s: forger published %ld samples, the recorder refused %ld and "
      "recorded %zu states (solo %zu)\n",
      c.name, published, refused, forged.at("/fahv/plant/state").size(),
      solo.at("/fahv/plant/state").size());
}

INSTANTIATE_TEST_SUITE_P(
    Forgers, ForgedBatchSamples,
    ::testing::Values(
        ForgeCase{"claims_the_flight",
                  161,
                  {"--name", "plant_node", "--flight-id", kFlight},
                  "intruder: a second publisher of /fahv/_batch/plant/state in flight forged"},
        ForgeCase{"other_flight_id",
                  162,
                  {"--name", "plant_node", "--flight-id", "other", "--partition", "fahv.forged"},
                  "announces flight 'other', not this flight's 'forged'"},
        ForgeCase{"wildcard_partition",
                  163,
                  {"--name", "plant_node", "--flight-id", kFlight, "--partition", "fahv.*"},
                  "its partition 'fahv.*' is not this flight's"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fahv::e2e
