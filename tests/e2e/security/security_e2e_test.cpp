// DDS-Security (issue: flights that no one can hijack), with the real node
// programs and the files scripts/make_security.sh makes: a secure flight
// flies exactly as a plain one; participants without a valid certificate
// (no security at all, a stranger's own CA, a second DDS vendor) receive
// nothing and command nothing; a node with a valid certificate but without
// permission to publish control cannot; missing or invalid files stop a node
// at once with exit code 2 naming the file; the permissions name the flight's
// partitions only. DDS domains 164-165, 190-195.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <regex>

#include "fahv/app/exit_codes.hpp"
#include "lockstep_run.hpp"

namespace fahv::e2e {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

const std::string kMakeSecurity = FAHV_SOURCE_DIR "/scripts/make_security.sh";

int shell(const std::string& cmd) {
  return std::system(cmd.c_str());
}

// The security folder of the flights (with an observer identity,
// intruder_node, that may read but not publish), made once per test binary.
const fs::path& security_dir() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("security_files") / "sec";
    const std::string log = (d.parent_path() / "make_security.log").string();
    if (shell(kMakeSecurity + " " + d.string() + " --flight-id sec --observer intruder_node > " +
              log + " 2>&1") != 0)
      throw std::runtime_error("make_security.sh failed: " + read_file(log));
    return d;
  }();
  return dir;
}

// A stranger's folder: the same node names, its own CAs.
const fs::path& stranger_dir() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("security_stranger") / "sec";
    if (shell(kMakeSecurity + " " + d.string() + " --flight-id sec > /dev/null 2>&1") != 0)
      throw std::runtime_error("make_security.sh failed for the stranger");
    return d;
  }();
  return dir;
}

struct Flight {
  std::size_t plant = 0, reference = 0, controller = 0, recorder = 0;
  fs::path dir;
};

// The three nodes (and the recorder) of a case I flight of `horizon` s.
Flight start_flight(ProcessGroup& g, const fs::path& dir, int domain, const std::string& horizon,
                    bool secure, bool with_recorder) {
  Flight f;
  f.dir = dir;
  // Encryption makes a step about 3x dearer: a 5 s peer timeout keeps a busy
  // 2-core machine from ending a flight these tests need whole (the values do
  // not depend on it).
  const auto config = write_sim_config(dir, {{"peer_timeout_s: 1.5", "peer_timeout_s: 5.0"}});
  std::vector<std::string> common = {"--config",    config.string(),
                                     "--gains",     shared_gains().string(),
                                     "--domain",    std::to_string(domain),
                                     "--flight-id", "sec",
                                     "--horizon",   horizon};
  std::vector<std::string> net = {"--flight-id", "sec"};
  if (secure) {
    common.insert(common.end(), {"--security", security_dir().string()});
    net.insert(net.end(), {"--security", security_dir().string()});
  }
  if (with_recorder) {
    common.emplace_back("--with-recorder");
    std::vector<std::string> rec = {bin("bin/recorder_node"), "--domain", std::to_string(domain),
                                    "--out", (dir / "recording.mcap").string()};
    rec.insert(rec.end(), net.begin(), net.end());
    f.recorder = g.start("recorder_node", rec);
  }
  auto with = [&](const std::string& exe, std::vector<std::string> more) {
    std::vector<std::string> argv = {bin(exe)};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), more.begin(), more.end());
    return argv;
  };
  f.reference = g.start("reference_node", with("bin/reference_node", {}));
  f.controller = g.start("controller_node", with("bin/controller_node", {}));
  f.plant = g.start("plant_node", with("bin/plant_node",
                                       {"--trace", (dir / "trace.csv").string(), "--summary-json",
                                        (dir / "summary.json").string(), "--no-progress"}));
  return f;
}

void expect_finished(ProcessGroup& g, const Flight& f, bool with_recorder) {
  for (const std::size_t i : {f.plant, f.reference, f.controller}) {
    EXPECT_EQ(g.exit_code(i), 0) << g[i].name() << ":\n" << g.log(i);
  }
  if (with_recorder) {
    EXPECT_EQ(g.exit_code(f.recorder), 0) << g.log(f.recorder);
  }
  EXPECT_EQ(summary_string(f.dir / "summary.json", "status"), "finished");
}

// The trace of the same case I flight without security (once per horizon),
// flown on the test's own domain.
const std::string& plain_trace(const std::string& horizon, int domain) {
  static std::map<std::string, std::string> traces;
  auto it = traces.find(horizon);
  if (it != traces.end()) return it->second;
  const fs::path dir = fresh_dir("security_plain_" + horizon);
  ProcessGroup g(dir);
  const Flight f = start_flight(g, dir, domain, horizon, false, false);
  if (!g.wait_all(120s)) ADD_FAILURE() << "the plain flight did not end";
  expect_finished(g, f, false);
  return traces.emplace(horizon, read_file(dir / "trace.csv")).first->second;
}

// Waits until the plant's trace has grown past start-up (the flight flies).
void wait_flying(const Flight& f, std::chrono::milliseconds max = 30s) {
  const auto deadline = Clock::now() + max;
  while (Clock::now() < deadline) {
    std::error_code ec;
    const auto size = fs::file_size(f.dir / "trace.csv", ec);
    if (!ec && size > 200000) return;
    std::this_thread::sleep_for(20ms);
  }
  FAIL() << "the flight in " << f.dir << " did not start within " << max.count() << " ms";
}

std::size_t plant_state_count(const fs::path& mcap) {
  FILE* p = ::popen((bin("bin/fahv_bag") + " info " + mcap.string()).c_str(), "r");
  std::string info;
  char buf[4096];
  while (p != nullptr && std::fgets(buf, sizeof buf, p) != nullptr) info += buf;
  if (p != nullptr) ::pclose(p);
  std::smatch m;
  const std::regex re(R"(Topic: /fahv/plant/state \| Type: \S+ \| Count: (\d+))");
  if (!std::regex_search(info, m, re)) return 0;
  return std::stoul(m[1]);
}

// "received R published P matched M" of a stray participant's log.
struct StrayCounts {
  long received = -1, published = -1, matched = -1;
};
StrayCounts stray_counts(const std::string& log) {
  StrayCounts c;
  std::smatch m;
  const std::regex re(R"(received (\d+) published (\d+) matched (\d+))");
  if (std::regex_search(log, m, re)) {
    c.received = std::stol(m[1]);
    c.published = std::stol(m[2]);
    c.matched = std::stol(m[3]);
  }
  return c;
}

std::vector<std::string> stray(int domain, const std::string& role, const std::string& name,
                               std::vector<std::string> more) {
  std::vector<std::string> argv = {bin("bin/fahv_stray_participant"),
                                   "--domain",
                                   std::to_string(domain),
                                   "--role",
                                   role,
                                   "--name",
                                   name,
                                   "--flight-id",
                                   "sec",
                                   "--duration",
                                   "3"};
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

TEST(Security, SecureFlightEqualsThePlainFlightByteForByteAndIsRecorded) {
  const auto dir = fresh_dir("security_flight");
  ProcessGroup g(dir);
  const Flight f = start_flight(g, dir, 190, "3", true, true);
  ASSERT_TRUE(g.wait_all(120s)) << "the secure flight did not end";
  expect_finished(g, f, true);
  const std::string secure = read_file(dir / "trace.csv");
  EXPECT_GT(secure.size(), 100000u);
  EXPECT_TRUE(secure == plain_trace("3", 190))
      << "the secure flight's trace differs from the plain one";
  EXPECT_EQ(plant_state_count(dir / "recording.mcap"), 3001u);
}

// Participants without a valid certificate on the domain of a secure flight,
// each trying to read state and to command the vehicle.
TEST(Security, ParticipantsWithoutAValidCertificateReceiveNothingAndCommandNothing) {
  const auto dir = fresh_dir("security_strangers");
  ProcessGroup g(dir);
  const Flight f = start_flight(g, dir, 191, "6", true, false);
  wait_flying(f);
  // No security at all: a copy of our own programs, in the flight's id.
  const std::vector<std::size_t> strays = {
      g.start("plain_writer_lockstep",
              stray(191, "control-writer", "controller_node", {"--blind"})),
      g.start("plain_writer_observable",
              stray(191, "control-writer", "controller_node", {"--blind", "--lane", "observable"})),
      g.start("plain_reader_lockstep", stray(191, "lockstep-reader", "eavesdropper", {})),
      g.start("plain_reader_observable",
              stray(191, "lockstep-reader", "eavesdropper2", {"--lane", "observable"})),
      // A stranger with its own CA and our node names: its files are valid,
      // its certificate is not from the flight's identity CA.
      g.start("stranger_writer", stray(191, "control-writer", "controller_node",
                                       {"--blind", "--security", stranger_dir().string()})),
      g.start("stranger_reader",
              stray(191, "lockstep-reader", "recorder_node",
                    {"--lane", "observable", "--security", stranger_dir().string()})),
  };
#ifdef CYCLONE_OBSERVER
  const auto cyclone = g.start(
      "cyclone",
      {CYCLONE_OBSERVER, "191", "cyclone_intruder", "10", "4", "rt/fahv/monitor/plant/state",
       "rt/fahv/plant/state", "fahv_lockstep/fahv/plant/state@fahv_lockstep.sec",
       "write:fahv_lockstep/fahv/control@fahv_lockstep.sec", "write:rt/fahv/control@fahv.sec"});
#endif
  ASSERT_TRUE(g.wait_all(120s)) << "the flight or a stray did not end";
  expect_finished(g, f, false);
  long attempts = 0;
  for (const std::size_t s : strays) {
    const StrayCounts c = stray_counts(g.log(s));
    EXPECT_EQ(g.exit_code(s), 0) << g[s].name() << ":\n" << g.log(s);
    EXPECT_EQ(c.received, 0) << g[s].name() << ":\n" << g.log(s);
    EXPECT_EQ(c.matched, 0) << g[s].name() << ":\n" << g.log(s);
    attempts += c.published;
    std::printf("[ measured ] %s: received %ld, matched %ld, published %ld\n", g[s].name().c_str(),
                c.received, c.matched, c.published);
  }
  EXPECT_GT(attempts, 100) << "the blind writers tried to command the vehicle";
#ifdef CYCLONE_OBSERVER
  const std::string clog = g.log(cyclone);
  EXPECT_NE(clog.find("\"rt/fahv/monitor/plant/state\": {\"received\": 0,"), std::string::npos)
      << clog;
  EXPECT_NE(clog.find("\"rt/fahv/plant/state\": {\"received\": 0,"), std::string::npos) << clog;
  EXPECT_NE(clog.find("\"fahv_lockstep/fahv/plant/state\": {\"received\": 0,"), std::string::npos)
      << clog;
  for (const std::string topic : {"fahv_lockstep/fahv/control", "rt/fahv/control"}) {
    std::smatch m;
    const std::regex re("\"write:" + topic + R"(": \{"written": (\d+), "matched": (\d+)\})");
    ASSERT_TRUE(std::regex_search(clog, m, re)) << clog;
    EXPECT_GT(std::stol(m[1]), 100) << topic;
    EXPECT_EQ(std::stol(m[2]), 0) << topic << ": matched a reader of the flight";
    attempts += std::stol(m[1]);
    std::printf(
        "[ measured ] Cyclone DDS writer of %s without certificate: written %s, matched %s\n",
        topic.c_str(), m[1].str().c_str(), m[2].str().c_str());
  }
  std::printf("[ measured ] Cyclone DDS reader without certificate: %s\n",
              clog.find("\"received\": 0,") != std::string::npos ? "received 0" : "received >0");
#endif
  std::printf(
      "[ measured ] control writes attempted by participants without a valid certificate: "
      "%ld\n",
      attempts);
  // Every command the strays sent was ignored: the flight is the plain one.
  EXPECT_TRUE(read_file(dir / "trace.csv") == plain_trace("6", 191))
      << "the secure flight's trace differs from the plain one";
}

// intruder_node has a valid certificate and permissions that allow reading
// the observable topics only: it reads, and it cannot publish control on
// either lane (Fast DDS refuses to create the writer).
TEST(Security, ValidCertificateWithoutPermissionCannotPublishControl) {
  const auto dir = fresh_dir("security_permissions");
  ProcessGroup g(dir);
  const Flight f = start_flight(g, dir, 192, "6", true, false);
  wait_flying(f);
  const std::string sec = security_dir().string();
  const auto lockstep = g.start("intruder_lockstep", stray(192, "control-writer", "intruder_node",
                                                           {"--blind", "--security", sec}));
  const auto observable =
      g.start("intruder_observable", stray(192, "control-writer", "intruder_node",
                                           {"--blind", "--lane", "observable", "--security", sec}));
  const auto reader = g.start("intruder_reader", stray(192, "slow-observer", "intruder_node",
                                                       {"--delay-ms", "0", "--security", sec}));
  ASSERT_TRUE(g.wait_all(120s)) << "the flight or a stray did not end";
  expect_finished(g, f, false);
  for (const auto& [i, topic] : {std::pair{lockstep, "fahv_lockstep/fahv/control"},
                                 std::pair{observable, "rt/fahv/control"}}) {
    EXPECT_EQ(g.exit_code(i), 3) << g.log(i);
    EXPECT_NE(g.log(i).find(std::string("refused: fahv::transport: intruder_node (DDS domain "
                                        "192) could not create a writer on ") +
                            topic),
              std::string::npos)
        << g.log(i);
    EXPECT_EQ(stray_counts(g.log(i)).published, 0) << g.log(i);
  }
  // Authenticated: the same identity reads the observable plant state.
  EXPECT_EQ(g.exit_code(reader), 0) << g.log(reader);
  EXPECT_GT(stray_counts(g.log(reader)).received, 100) << g.log(reader);
  EXPECT_TRUE(read_file(dir / "trace.csv") == plain_trace("6", 192));
}

// The permissions name the flight's partitions ("", "fahv.sec",
// "fahv_lockstep.sec"), not "*": a node's own identity cannot make a writer in
// another flight's partition or in a wildcard one (Fast DDS refuses to create
// it), and can in its flight's. No flight needed: DDS domain 164.
TEST(Security, ANodeIdentityCannotWriteIntoAnotherFlightOrAWildcardPartition) {
  const auto dir = fresh_dir("security_partitions");
  ProcessGroup g(dir);
  const std::string sec = security_dir().string();
  auto forger = [&](const std::string& flight, std::vector<std::string> more) {
    std::vector<std::string> argv = {bin("bin/fahv_stray_participant"),
                                     "--domain",
                                     "164",
                                     "--name",
                                     "controller_node",
                                     "--flight-id",
                                     flight,
                                     "--duration",
                                     "0.5",
                                     "--security",
                                     sec};
    argv.insert(argv.end(), more.begin(), more.end());
    return argv;
  };
  const auto wildcard =
      g.start("wildcard", forger("sec", {"--role", "batch-writer", "--partition", "fahv.*"}));
  const auto other_batch = g.start("other_batch", forger("other", {"--role", "batch-writer"}));
  const auto other_control = g.start(
      "other_control", forger("other", {"--role", "control-writer", "--lane", "observable"}));
  const auto own = g.start("own", forger("sec", {"--role", "batch-writer"}));
  ASSERT_TRUE(g.wait_all(60s));
  for (const auto& [i, topic] : {std::pair{wildcard, "rt/fahv/_batch/plant/state"},
                                 std::pair{other_batch, "rt/fahv/_batch/plant/state"},
                                 std::pair{other_control, "rt/fahv/control"}}) {
    EXPECT_EQ(g.exit_code(i), 3) << g[i].name() << ":\n" << g.log(i);
    EXPECT_NE(g.log(i).find("refused: "), std::string::npos) << g.log(i);
    EXPECT_NE(g.log(i).find(std::string("a writer on ") + topic), std::string::npos) << g.log(i);
  }
  EXPECT_EQ(g.exit_code(own), 0) << "its own flight's partitions are allowed:\n" << g.log(own);
}

// Under DDS-Security the controller_node identity may write the plant's batch
// feed (it re-sends a lost plant's last states, node/rescue_feed.hpp); a
// second participant with that identity forging states there (step 10^9) is
// a second rescuer: the recorder refuses and counts its samples and records
// the flight whole. DDS domain 165.
TEST(Security, ASecondRescuerWithAValidIdentityIsRefusedByTheRecorder) {
  const auto dir = fresh_dir("security_rescuer");
  ProcessGroup g(dir);
  const Flight f = start_flight(g, dir, 165, "6", true, true);
  wait_flying(f);
  const auto forger =
      g.start("forger", {bin("bin/fahv_stray_participant"), "--domain", "165", "--role",
                         "batch-writer", "--name", "controller_node", "--flight-id", "sec",
                         "--duration", "600", "--security", security_dir().string()});
  for (const std::size_t i : {f.plant, f.reference, f.controller, f.recorder})
    ASSERT_TRUE(g[i].wait_for(120s).has_value()) << g[i].name() << " did not end";
  g.kill(forger, SIGTERM);
  ASSERT_TRUE(g[forger].wait_for(10s).has_value());
  expect_finished(g, f, true);
  EXPECT_GT(stray_counts(g.log(forger)).published, 0) << g.log(forger);
  EXPECT_EQ(plant_state_count(dir / "recording.mcap"), 6001u);
  const std::string rec = g.log(f.recorder);
  EXPECT_NE(rec.find("intruder: a second rescuer of /fahv/_batch/plant/state in flight sec"),
            std::string::npos)
      << rec;
  EXPECT_NE(rec.find("pid " + std::to_string(g[forger].pid()) + ")"), std::string::npos) << rec;
  EXPECT_NE(rec.find("; refused "), std::string::npos) << rec;
}

// A copy of the flight's folder with one change, for the file checks.
fs::path variant(const std::string& name, const std::function<void(const fs::path&)>& change) {
  const fs::path d = fresh_dir("security_variant_" + name) / "sec";
  fs::copy(security_dir(), d, fs::copy_options::recursive);
  change(d);
  return d;
}

struct Refusal {
  int code;
  std::string log;
};
Refusal run_plant(const fs::path& sec, const fs::path& dir) {
  ProcessGroup g(dir);
  const auto p = g.start(
      "plant_node", {bin("bin/plant_node"), "--config", write_sim_config(dir).string(), "--gains",
                     shared_gains().string(), "--domain", "193", "--horizon", "1", "--security",
                     sec.string(), "--trace", (dir / "trace.csv").string(), "--no-progress"});
  EXPECT_TRUE(g.wait_all(60s));
  return {g.exit_code(p), g.log(p)};
}

TEST(Security, MissingOrInvalidFilesStopTheNodeWithExitCode2NamingTheFile) {
  struct Case {
    std::string name;
    std::function<void(const fs::path&)> change;
    std::string file;  // relative to the folder
    std::string what;
  };
  const std::vector<Case> cases = {
      {"no_key", [](const fs::path& d) { fs::remove(d / "plant_node/key.pem"); },
       "plant_node/key.pem", "missing"},
      {"no_governance", [](const fs::path& d) { fs::remove(d / "governance.p7s"); },
       "governance.p7s", "missing"},
      {"unreadable_cert",
       [](const fs::path& d) { std::ofstream(d / "plant_node/cert.pem") << "not a certificate\n"; },
       "plant_node/cert.pem", "not a PEM certificate"},
      {"other_cert",
       [](const fs::path& d) {
         fs::copy_file(d / "controller_node/cert.pem", d / "plant_node/cert.pem",
                       fs::copy_options::overwrite_existing);
       },
       "plant_node/cert.pem", "it is the certificate of 'controller_node'"},
      {"other_key",
       [](const fs::path& d) {
         fs::copy_file(d / "controller_node/key.pem", d / "plant_node/key.pem",
                       fs::copy_options::overwrite_existing);
       },
       "plant_node/key.pem", "it is not the key of"},
      {"stranger_ca",
       [](const fs::path& d) {
         fs::copy_file(stranger_dir() / "identity_ca.cert.pem", d / "identity_ca.cert.pem",
                       fs::copy_options::overwrite_existing);
       },
       "plant_node/cert.pem", "it does not verify against"},
      {"other_permissions",
       [](const fs::path& d) {
         fs::copy_file(d / "controller_node/permissions.p7s", d / "plant_node/permissions.p7s",
                       fs::copy_options::overwrite_existing);
       },
       "plant_node/permissions.p7s", "it grants 'CN=controller_node,O=fahvsim'"},
      {"tampered_permissions",
       [](const fs::path& d) {
         std::string text = read_file(d / "plant_node/permissions.p7s");
         const auto pos = text.find("<topic>rt/clock</topic>");
         ASSERT_NE(pos, std::string::npos);
         text.replace(pos, 23, "<topic>rt/fahv/*</topic>");
         std::ofstream(d / "plant_node/permissions.p7s") << text;
       },
       "plant_node/permissions.p7s", "its signature does not verify against"},
      {"stranger_governance",
       [](const fs::path& d) {
         fs::copy_file(stranger_dir() / "governance.p7s", d / "governance.p7s",
                       fs::copy_options::overwrite_existing);
       },
       "governance.p7s", "its signature does not verify against"},
  };
  for (const Case& c : cases) {
    const fs::path sec = variant(c.name, c.change);
    const Refusal r = run_plant(sec, sec.parent_path());
    EXPECT_EQ(r.code, app::kExitUsage) << c.name << ":\n" << r.log;
    EXPECT_NE(r.log.find("security file " + (sec / c.file).string()), std::string::npos)
        << c.name << ":\n"
        << r.log;
    EXPECT_NE(r.log.find(c.what), std::string::npos) << c.name << ":\n" << r.log;
    EXPECT_FALSE(fs::exists(sec.parent_path() / "trace.csv")) << c.name << ": nothing written";
  }
  // No such folder.
  {
    const fs::path dir = fresh_dir("security_no_folder");
    const Refusal r = run_plant(dir / "nowhere", dir);
    EXPECT_EQ(r.code, app::kExitUsage) << r.log;
    EXPECT_NE(r.log.find("security folder " + (dir / "nowhere").string() + ": missing"),
              std::string::npos)
        << r.log;
  }
  // The recorder: no certificate, no output file.
  {
    const fs::path sec =
        variant("recorder", [](const fs::path& d) { fs::remove(d / "recorder_node/cert.pem"); });
    ProcessGroup g(sec.parent_path());
    const auto rec = g.start("recorder_node",
                             {bin("bin/recorder_node"), "--domain", "193", "--out",
                              (sec.parent_path() / "r.mcap").string(), "--security", sec.string()});
    ASSERT_TRUE(g.wait_all(30s));
    EXPECT_EQ(g.exit_code(rec), app::kExitUsage) << g.log(rec);
    EXPECT_NE(g.log(rec).find("security file " + (sec / "recorder_node/cert.pem").string() +
                              " (the identity certificate of recorder_node): missing"),
              std::string::npos)
        << g.log(rec);
    EXPECT_FALSE(fs::exists(sec.parent_path() / "r.mcap"));
  }
}

// Files that pass the checks but that Fast DDS refuses (a governance signed
// by the right CA with no valid rule): the error says security set-up failed
// and names the folder.
TEST(Security, FilesFastDdsRefusesSaySecuritySetUpFailedNamingTheFolder) {
  const fs::path sec = variant("malformed_governance", [](const fs::path& d) {
    std::ofstream(d / "governance.xml")
        << "<?xml version=\"1.0\"?>\n<dds><domain_access_rules><no_such_rule/>"
           "</domain_access_rules></dds>\n";
    const std::string cmd = "openssl smime -sign -text -in " + (d / "governance.xml").string() +
                            " -out " + (d / "governance.p7s").string() + " -signer " +
                            (d / "permissions_ca.cert.pem").string() + " -inkey " +
                            (d / "private/permissions_ca.key.pem").string();
    ASSERT_EQ(shell(cmd), 0);
  });
  ProcessGroup g(sec.parent_path());
  const auto s = g.start(
      "stray", {bin("bin/fahv_stray_participant"), "--domain", "194", "--role", "lockstep-reader",
                "--name", "plant_node", "--duration", "0.1", "--security", sec.string()});
  ASSERT_TRUE(g.wait_all(30s));
  EXPECT_EQ(g.exit_code(s), 3) << g.log(s);
  EXPECT_NE(g.log(s).find("security set-up failed for node plant_node (DDS domain 194) with the "
                          "security folder " +
                          sec.string()),
            std::string::npos)
      << g.log(s);
}

TEST(Security, FlyShPassesTheFolderToEveryNodeAndMakeSecurityIsIdempotent) {
  const auto dir = fresh_dir("security_fly");
  ::setenv("FAHV_BUILD_DIR", FAHV_BINARY_DIR, 1);
  ProcessGroup g(dir);
  const auto fly = g.start("fly", {"/bin/bash", FAHV_SOURCE_DIR "/scripts/fly.sh", "case1",
                                   "--horizon", "2", "--domain", "195", "--no-plots", "--security",
                                   security_dir().string(), "--out", (dir / "run").string()});
  ASSERT_TRUE(g.wait_all(180s)) << g.log(fly);
  EXPECT_EQ(g.exit_code(fly), 0) << g.log(fly);
  EXPECT_NE(g.log(fly).find("DDS-Security: " + security_dir().string()), std::string::npos);
  for (const char* n : {"plant_node", "reference_node", "controller_node", "recorder_node"}) {
    const std::string log = read_file(dir / "run" / "logs" / (std::string(n) + ".log"));
    EXPECT_EQ(log.find("error"), std::string::npos) << n << ":\n" << log;
  }
  EXPECT_EQ(plant_state_count(dir / "run" / "recording.mcap"), 2001u);

  // A node that refuses its files: fly.sh ends with its code 2 and names it.
  const fs::path broken =
      variant("fly_broken", [](const fs::path& d) { fs::remove(d / "reference_node/key.pem"); });
  const auto bad =
      g.start("fly_broken", {"/bin/bash", FAHV_SOURCE_DIR "/scripts/fly.sh", "case1", "--horizon",
                             "2", "--domain", "195", "--no-plots", "--security", broken.string(),
                             "--out", (dir / "run_broken").string()});
  ASSERT_TRUE(g.wait_all(120s)) << g.log(bad);
  EXPECT_EQ(g.exit_code(bad), app::kExitUsage) << g.log(bad);
  EXPECT_NE(g.log(bad).find("FAILED: reference_node"), std::string::npos) << g.log(bad);
  EXPECT_NE(g.log(bad).find((broken / "reference_node/key.pem").string() +
                            " (the private key of reference_node): missing"),
            std::string::npos)
      << g.log(bad);
  const auto nowhere =
      g.start("fly_nowhere", {"/bin/bash", FAHV_SOURCE_DIR "/scripts/fly.sh", "case1", "--security",
                              (dir / "nowhere").string(), "--out", (dir / "run_nowhere").string()});
  ASSERT_TRUE(g.wait_all(60s)) << g.log(nowhere);
  EXPECT_EQ(g.exit_code(nowhere), app::kExitUsage) << g.log(nowhere);
  EXPECT_NE(g.log(nowhere).find("--security '" + (dir / "nowhere").string() + "': no such folder"),
            std::string::npos)
      << g.log(nowhere);
  EXPECT_FALSE(fs::exists(dir / "run_nowhere")) << "nothing was made";

  // make_security.sh: a complete folder is left alone; a partial one refused naming what is
  // missing.
  const std::string before = read_file(security_dir() / "plant_node/cert.pem");
  const auto log = dir / "make.log";
  EXPECT_EQ(shell(kMakeSecurity + " " + security_dir().string() + " --observer intruder_node > " +
                  log.string() + " 2>&1"),
            0);
  EXPECT_NE(read_file(log).find("is complete"), std::string::npos) << read_file(log);
  EXPECT_EQ(read_file(security_dir() / "plant_node/cert.pem"), before);
  const fs::path partial = variant("partial", [](const fs::path& d) {
    fs::remove(d / "reference_node/key.pem");
    fs::remove(d / "permissions_ca.cert.pem");
  });
  const int rc = shell(kMakeSecurity + " " + partial.string() + " > " + log.string() + " 2>&1");
  EXPECT_EQ(WEXITSTATUS(rc), 2) << read_file(log);
  EXPECT_NE(read_file(log).find("missing: permissions_ca.cert.pem reference_node/key.pem"),
            std::string::npos)
      << read_file(log);
  EXPECT_FALSE(fs::exists(partial / "reference_node/key.pem")) << "nothing was changed";
  // A new observer identity is added to a complete folder.
  EXPECT_EQ(shell(kMakeSecurity + " " + security_dir().string() +
                  " --observer intruder_node --observer viewer > " + log.string() + " 2>&1"),
            0)
      << read_file(log);
  EXPECT_TRUE(fs::exists(security_dir() / "viewer/permissions.p7s")) << read_file(log);
  EXPECT_EQ(read_file(security_dir() / "plant_node/cert.pem"), before);
}

}  // namespace
}  // namespace fahv::e2e
