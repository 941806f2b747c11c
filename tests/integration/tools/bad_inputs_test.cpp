// Every bad input a user can give the programs, in one table: the input (a file
// edit, an option, a damaged recording), the program it goes to and the exact
// error it must give. Each row runs the real program on real files; a row
// passes when the program exits with the expected code (never 0, never a
// signal) and prints the expected sentence. The test prints the tally: inputs
// tried, clear errors, crashes, silent acceptances.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../recording/synthetic_run.hpp"
#include "child_process.hpp"
#include "fahv/app/exit_codes.hpp"
#include "fahv/gains/file_hash.hpp"

namespace {

namespace fs = std::filesystem;
using fahv::testing::ChildProcess;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
    s.replace(pos, from.size(), to);
  return s;
}

// One file edit: the first `from` in the file becomes `to`.
struct Edit {
  std::string file;  // sim | vehicle | design | campaign | gains
  std::string from;
  std::string to;
};

struct Case {
  std::string input;  // what a user gave, for the report
  std::string
      program;  // inprocess | plant | synthesis | campaign | recorder | bag | fly | config | report
  std::vector<Edit> edits;        // on the case folder's copies
  std::vector<std::string> args;  // {dir} is the case folder
  int code;                       // expected exit code
  std::string error;              // expected sentence ({dir} is the case folder)
  std::function<void(const fs::path&)> prepare = {};       // extra set-up of the case folder
  std::function<std::string(const fs::path&)> after = {};  // "" or what is wrong afterwards
  std::vector<std::string> env = {};                       // NAME=VALUE for the program
  double within_s = 0.0;  // > 0: the refusal must come within this wall time
};

constexpr int kUsage = fahv::app::kExitUsage;
constexpr int kInternal = fahv::app::kExitInternal;

std::string program_path(const std::string& program) {
  if (program == "inprocess") return FAHV_INPROCESS;
  if (program == "plant") return FAHV_PLANT_NODE;
  if (program == "synthesis") return FAHV_SYNTHESIS_TOOL;
  if (program == "campaign") return FAHV_CAMPAIGN;
  if (program == "recorder") return FAHV_RECORDER_NODE;
  if (program == "bag") return FAHV_BAG;
  if (program == "config") return FAHV_CONFIG_TOOL;
  if (program == "report") return FAHV_MODEL_REPORT;
  if (program == "fly") return FAHV_SOURCE_DIR "/scripts/fly.sh";
  throw std::invalid_argument(program);
}

fs::path file_of(const fs::path& dir, const std::string& which) {
  if (which == "campaign") return dir / "campaigns" / "smoke.yaml";
  return dir / (which + ".yaml");
}

// A recording: the MCAP magic, then bytes that are no MCAP record.
void garbage_after_magic(const fs::path& dir) {
  write(dir / "garbage.mcap", std::string("\x89MCAP0\r\n", 8) + std::string(200, '\x42'));
}

fs::path g_sample;  // a valid recording of synthetic steps (SetUpTestSuite)

void sample_recording(const fs::path& dir) {
  fs::copy_file(g_sample, dir / "rec.mcap");
}

std::string csv_files_left(const fs::path& dir) {
  std::string left;
  if (!fs::exists(dir)) return left;
  for (const auto& f : fs::directory_iterator(dir)) left += " " + f.path().filename().string();
  return left.empty() ? "" : "CSV files left behind:" + left;
}

// The attack of issue 26: the leading digit of the first entry of matrix
// `key` changed (d -> d + 1) and the content digest recomputed, so that only
// the gains' mathematics can refuse the file.
std::function<void(const fs::path&)> rehashed_digit_edit(const std::string& key) {
  return [key](const fs::path& dir) {
    std::string text = read(dir / "gains.yaml");
    const std::string head = "\n" + key + ":\n  - [";
    auto pos = text.find(head);
    ASSERT_NE(pos, std::string::npos) << key;
    pos = text.find_first_of("123456789", pos + head.size());
    text[pos] = text[pos] == '9' ? '8' : static_cast<char>(text[pos] + 1);
    const auto digest = text.rfind("\ncontent_sha256: ");
    ASSERT_NE(digest, std::string::npos);
    text.resize(digest + 1);
    text += "content_sha256: \"" + fahv::gains::sha256_text(text) +
            "\"  # SHA-256 of every byte above this line\n";
    write(dir / "gains.yaml", text);
  };
}

// Nothing written by a refused flight: neither its trace nor its summary.
std::string outputs_left(const fs::path& dir) {
  std::string left;
  for (const char* f : {"trace.csv", "summary.json"})
    if (fs::exists(dir / f)) left += std::string(" ") + f;
  return left.empty() ? "" : "written although refused:" + left;
}

std::vector<Case> table() {
  const std::string sim = "{dir}/sim.yaml";
  const std::string gains = "{dir}/gains.yaml";
  const std::vector<std::string> fly_base = {"--config", sim, "--gains", gains, "--quiet"};
  auto inproc = [&](std::vector<std::string> extra) {
    std::vector<std::string> a{"--config", sim, "--gains", gains, "--quiet"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  auto plant = [&](std::vector<std::string> extra) {
    // Domain 209 of this developer's range: never joined (every row fails first).
    std::vector<std::string> a{"--config",      sim,        "--gains", gains,
                               "--no-progress", "--domain", "209"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const std::vector<std::string> synth{"--vehicle", "{dir}/vehicle.yaml",
                                       "--design",  "{dir}/design.yaml",
                                       "--out",     "{dir}/new_gains.yaml"};
  const std::vector<std::string> campaign{"{dir}/campaigns/smoke.yaml",
                                          "--gains",
                                          gains,
                                          "--out",
                                          "{dir}/out",
                                          "--quiet",
                                          "--jobs",
                                          "1"};
  const std::string cfg_err = "configuration error: ";
  auto loop_range = [&](const std::string& key, const std::string& from, const std::string& to,
                        const std::string& range) {
    return Case{"sim.yaml loop." + key + ": " + to,
                "inprocess",
                {{"sim", key + ": " + from, key + ": " + to}},
                inproc({}),
                kUsage,
                cfg_err + "{dir}/sim.yaml: key 'loop." + key + "' = '" + to +
                    "': expected a number in " + range};
  };
  auto sim_range = [&](const std::string& path, const std::string& from, const std::string& to,
                       const std::string& range) {
    const std::string key = path.substr(path.rfind('.') + 1);
    return Case{"sim.yaml " + path + ": " + to,
                "inprocess",
                {{"sim", from, key + ": " + to}},
                inproc({}),
                kUsage,
                cfg_err + "{dir}/sim.yaml: key '" + path + "' = '" + to +
                    "': expected a number in " + range};
  };
  auto vehicle_range = [&](const std::string& path, const std::string& from, const std::string& to,
                           const std::string& range) {
    const std::string key = path.substr(path.rfind('.') + 1);
    return Case{"vehicle.yaml " + path + ": " + to,
                "synthesis",
                {{"vehicle", from, key + ": " + to}},
                synth,
                kUsage,
                cfg_err + "{dir}/vehicle.yaml: key '" + path + "' = '" + to +
                    "': expected a number in " + range};
  };
  auto design_range = [&](const std::string& path, const std::string& from, const std::string& to,
                          const std::string& range) {
    const std::string key = path.substr(path.rfind('.') + 1);
    return Case{"design.yaml " + path + ": " + to,
                "synthesis",
                {{"design", from, key + ": " + to}},
                synth,
                kUsage,
                cfg_err + "{dir}/design.yaml: key '" + path + "' = '" + to +
                    "': expected a number in " + range};
  };
  auto campaign_range = [&](const std::string& path, const std::string& from, const std::string& to,
                            const std::string& range) {
    const std::string key = path.substr(path.rfind('.') + 1);
    return Case{"campaign " + path + ": " + to,
                "campaign",
                {{"campaign", from, key + ": " + to}},
                campaign,
                kUsage,
                "{dir}/campaigns/smoke.yaml: key '" + path + "' = '" + to +
                    "': expected a number in " + range};
  };
  auto horizon_option = [&](const std::string& v, const std::string& program) {
    const std::string name = program == "plant" ? "plant_node" : "fahv_inprocess";
    return Case{"--horizon " + v + " (" + name + ")",
                program,
                {},
                program == "plant" ? plant({"--horizon", v}) : inproc({"--horizon", v}),
                kUsage,
                name + ": usage error: --horizon: '" + v +
                    "': expected a finite number in [1e-05, 3600] s"};
  };
  const std::string gains_digest_error =
      "{dir}/gains.yaml: key 'content_sha256' = '";  // then the recorded digest
  const std::string digest_tail =
      ": the file was edited by hand or damaged; run synthesis_tool again";

  std::vector<Case> t = {
      // --- the crashes -------------------------------------------------
      {"sim.yaml loop.progress_interval_s: 1.0e30 (plant_node)",
       "plant",
       {{"sim", "progress_interval_s: 10.0", "progress_interval_s: 1.0e30"}},
       plant({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.progress_interval_s' = '1.0e30': expected a number "
                 "in [1e-05, 3600] s"},
      loop_range("progress_interval_s", "10.0", "1.0e30", "[1e-05, 3600] s"),
      loop_range("control_period_s", "0.001", "1e-300", "[1e-05, 0.1] s"),
      {"sim.yaml loop.control_period_s: 1e-300 (plant_node)",
       "plant",
       {{"sim", "control_period_s: 0.001", "control_period_s: 1e-300"}},
       plant({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.control_period_s' = '1e-300': expected a number in "
                 "[1e-05, 0.1] s"},
      // --- the silent acceptances ---------------------------------------
      {"sim.yaml: loop.horizon_s twice",
       "inprocess",
       {{"sim", "  horizon_s: 300.0", "  horizon_s: 300.0\n  horizon_s: 5.0"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.horizon_s' appears twice (lines 9 and 10): expected "
                 "each key once"},
      loop_range("horizon_s", "300.0", "1e300", "[1e-05, 3600] s"),
      loop_range("horizon_s", "300.0", "1e5", "[1e-05, 3600] s"),
      {"sim.yaml loop.horizon_s: 0.0005 (shorter than the period)",
       "inprocess",
       {{"sim", "horizon_s: 300.0", "horizon_s: 0.0005"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.horizon_s' = '0.0005': expected at least one "
                 "loop.control_period_s = 0.001 s (the flight would have no step)"},
      {"sim.yaml loop.horizon_s: 3000 with a 1e-5 s period (3e8 steps)",
       "inprocess",
       {{"sim", "horizon_s: 300.0", "horizon_s: 3000"},
        {"sim", "control_period_s: 0.001", "control_period_s: 0.00001"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.horizon_s' = '3000': expected at most 1e+08 control "
                 "periods of 1e-05 s"},
      loop_range("startup_timeout_s", "30.0", "1e300", "[0.1, 3600] s (wall time)"),
      {"sim.yaml loop.startup_timeout_s: 1e300 (plant_node)",
       "plant",
       {{"sim", "startup_timeout_s: 30.0", "startup_timeout_s: 1e300"}},
       plant({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.startup_timeout_s' = '1e300': expected a number in "
                 "[0.1, 3600] s (wall time)"},
      loop_range("peer_timeout_s", "1.5", "0", "[0.1, 3600] s (wall time)"),
      loop_range("peer_timeout_s", "1.5", "1e9", "[0.1, 3600] s (wall time)"),
      loop_range("clock_period_s", "0.05", "100", "[1e-05, 10] s"),
      loop_range("progress_interval_s", "10.0", "-1", "[1e-05, 3600] s"),
      horizon_option("-5", "inprocess"),
      horizon_option("0", "inprocess"),
      horizon_option("nan", "inprocess"),
      horizon_option("inf", "inprocess"),
      horizon_option("1e5", "inprocess"),
      horizon_option("soon", "inprocess"),
      horizon_option("-5", "plant"),
      horizon_option("inf", "plant"),
      {"--horizon 0.0005 (shorter than the period)",
       "inprocess",
       {},
       inproc({"--horizon", "0.0005"}),
       kUsage,
       cfg_err + "--horizon 0.0005: expected at least one loop.control_period_s = 0.001 s (the "
                 "flight would have no step)"},
      {"--summary-json into a missing folder (fahv_inprocess)",
       "inprocess",
       {},
       inproc({"--horizon", "0.01", "--summary-json", "{dir}/missing/summary.json"}),
       kUsage,
       cfg_err + "--summary-json '{dir}/missing/summary.json': its folder {dir}/missing does not "
                 "exist; expected a file path that can be written"},
      {"--summary-json into a missing folder (plant_node)",
       "plant",
       {},
       plant({"--summary-json", "{dir}/missing/summary.json"}),
       kUsage,
       cfg_err + "--summary-json '{dir}/missing/summary.json': its folder {dir}/missing does not "
                 "exist; expected a file path that can be written"},
      {"--summary-txt under a regular file",
       "inprocess",
       {},
       inproc({"--horizon", "0.01", "--summary-txt", "{dir}/sim.yaml/summary.txt"}),
       kUsage,
       cfg_err + "--summary-txt '{dir}/sim.yaml/summary.txt': {dir}/sim.yaml is not a folder; "
                 "expected a file path that can be written"},
      {"--trace is a folder (plant_node)",
       "plant",
       {},
       plant({"--trace", "{dir}"}),
       kUsage,
       cfg_err + "--trace '{dir}': is a folder; expected a file path (e.g. inside it)"},
      {"--trace is a folder (fahv_inprocess)",
       "inprocess",
       {},
       inproc({"--horizon", "0.01", "--trace", "{dir}/campaigns"}),
       kUsage,
       cfg_err + "--trace '{dir}/campaigns': is a folder; expected a file path (e.g. inside it)"},
      {"recorder --flush-period nan",
       "recorder",
       {},
       {"--out", "{dir}/r.mcap", "--flush-period", "nan"},
       kUsage,
       "recorder_node: usage error: --flush-period: 'nan': expected a finite number in [0.001, "
       "3600] s"},
      {"recorder --grace nan",
       "recorder",
       {},
       {"--out", "{dir}/r.mcap", "--grace", "nan"},
       kUsage,
       "recorder_node: usage error: --grace: 'nan': expected a finite number in [0.01, 3600] s"},
      {"recorder --grace -1",
       "recorder",
       {},
       {"--out", "{dir}/r.mcap", "--grace", "-1"},
       kUsage,
       "recorder_node: usage error: --grace: '-1': expected a finite number in [0.01, 3600] s"},
      {"recorder --out a folder",
       "recorder",
       {},
       {"--out", "{dir}", "--domain", "209"},
       kUsage,
       "recorder_node: configuration error: --out '{dir}': is a folder; expected a file path (e.g. "
       "inside it)"},
      {"recorder --out an existing file without --overwrite",
       "recorder",
       {},
       {"--out", "{dir}/sim.yaml", "--domain", "209"},
       kUsage,
       "recorder_node: configuration error: --out '{dir}/sim.yaml': exists (it is never "
       "replaced); expected a new file"},
      {"recorder --out in a missing folder",
       "recorder",
       {},
       {"--out", "{dir}/no/such/r.mcap", "--domain", "209"},
       kUsage,
       "recorder_node: configuration error: --out '{dir}/no/such/r.mcap': its folder "
       "{dir}/no/such does not exist; expected a file path that can be written"},
      {"fahv_bag info on garbage after the magic",
       "bag",
       {},
       {"info", "{dir}/garbage.mcap"},
       kInternal,
       "fahv_bag: Cannot read the MCAP file '{dir}/garbage.mcap': the first record after the "
       "magic bytes (opcode 0x42) is not a Header: not an MCAP recording, or damaged at its "
       "start.",
       garbage_after_magic},
      {"fahv_bag info --recover on garbage after the magic",
       "bag",
       {},
       {"info", "--recover", "{dir}/garbage.mcap"},
       kInternal,
       "fahv_bag: Cannot read the MCAP file '{dir}/garbage.mcap': the first record after the "
       "magic bytes (opcode 0x42) is not a Header",
       garbage_after_magic},
      {"fahv_bag export on garbage after the magic",
       "bag",
       {},
       {"export", "{dir}/garbage.mcap", "--csv", "{dir}/csv"},
       kInternal,
       "fahv_bag: Cannot read the MCAP file '{dir}/garbage.mcap': the first record after the "
       "magic bytes (opcode 0x42) is not a Header",
       garbage_after_magic,
       [](const fs::path& d) { return csv_files_left(d / "csv"); }},
      {"fahv_bag info on a file of magic bytes only",
       "bag",
       {},
       {"info", "{dir}/magic.mcap"},
       kInternal,
       "fahv_bag: Cannot read the MCAP file '{dir}/magic.mcap': no complete record after the "
       "magic bytes",
       [](const fs::path& d) { write(d / "magic.mcap", std::string("\x89MCAP0\r\n", 8)); }},
      {"fahv_bag info on a YAML file",
       "bag",
       {},
       {"info", "{dir}/sim.yaml"},
       kInternal,
       "fahv_bag: The file '{dir}/sim.yaml' is not an MCAP file: it does not start with the MCAP "
       "magic bytes."},
      {"fahv_bag info on a missing file",
       "bag",
       {},
       {"info", "{dir}/none.mcap"},
       kUsage,
       "fahv_bag: configuration error: {dir}/none.mcap: no such file or run folder"},
      {"fahv_bag export to a full disk (file size limit 4 KiB)",
       "bag",
       {},
       {"export", "{dir}/rec.mcap", "--csv", "{dir}/csv"},
       kInternal,
       "' (row ",  // "Cannot write the CSV file '<file>' (row N)."
       sample_recording,
       [](const fs::path& d) { return csv_files_left(d / "csv"); },
       {"FAHV_TEST_FSIZE_KIB=4"}},
      {"fahv_bag export --csv under a regular file",
       "bag",
       {},
       {"export", "{dir}/rec.mcap", "--csv", "{dir}/sim.yaml/csv"},
       kUsage,
       "fahv_bag: configuration error: --csv '{dir}/sim.yaml/csv': {dir}/sim.yaml is not a "
       "folder; expected a folder that can be written (created if missing)",
       sample_recording},
      {"fahv_bag recover onto an existing file",
       "bag",
       {},
       {"recover", "{dir}/rec.mcap", "{dir}/sim.yaml"},
       kUsage,
       "fahv_bag: configuration error: recover: OUT '{dir}/sim.yaml': exists (it is never "
       "replaced); expected a new file",
       sample_recording},
      {"fahv_bag recover onto itself",
       "bag",
       {},
       {"recover", "{dir}/rec.mcap", "{dir}/rec.mcap"},
       kUsage,
       "fahv_bag: configuration error: recover: OUT '{dir}/rec.mcap' is the input itself; "
       "expected another file",
       sample_recording},
      // --- gains nobody checked --------------------------------------------------
      {"gains made for another vehicle (fahv_inprocess)",
       "inprocess",
       {{"vehicle", "m: 300.0", "m: 310.0"}},
       inproc({"--horizon", "0.01"}),
       kUsage,
       cfg_err + "{dir}/gains.yaml: made for another vehicle: it was synthesized from "},
      {"gains made for another vehicle (plant_node)",
       "plant",
       {{"vehicle", "m: 300.0", "m: 310.0"}},
       plant({}),
       kUsage,
       cfg_err + "{dir}/gains.yaml: made for another vehicle: it was synthesized from "},
      {"gains whose recorded input hash was edited",
       "inprocess",
       {{"gains", "\"vehicle_sha256\": \"", "\"vehicle_sha256\": \"0"}},
       inproc({"--horizon", "0.01"}),
       kUsage,
       cfg_err + gains_digest_error},
      {"gains edited by hand (a number of K)",
       "inprocess",
       {{"gains", "q: ", "q: 2"}},
       inproc({"--horizon", "0.01"}),
       kUsage,
       cfg_err + gains_digest_error},
      {"gains edited by hand (plant_node)",
       "plant",
       {{"gains", "q: ", "q: 2"}},
       plant({}),
       kUsage,
       digest_tail},
      {"gains edited by hand (a comment only)",
       "inprocess",
       {{"gains", "# Controller gains", "# My controller gains"}},
       inproc({"--horizon", "0.01"}),
       kUsage,
       digest_tail},
      {"gains cut short",
       "inprocess",
       {},
       inproc({"--horizon", "0.01"}),
       kUsage,
       cfg_err + "{dir}/gains.yaml: key 'content_sha256': missing as the last line (the file is "
                 "cut short, was edited, or was written by an older synthesis_tool)",
       [](const fs::path& d) {
         const std::string g = read(d / "gains.yaml");
         write(d / "gains.yaml", g.substr(0, g.size() * 2 / 3));
       }},
      {"gains with one digit of M changed and its digest recomputed",
       "inprocess",
       {},
       inproc({"--horizon", "0.01", "--trace", "{dir}/trace.csv", "--summary-json",
               "{dir}/summary.json"}),
       kUsage,
       "': expected A - Am = B M (Assumption 3, Eq. 4): componentwise relative residual <= "
       "1e-13",
       rehashed_digit_edit("M"),
       outputs_left,
       {},
       1.0},
      {"gains with one digit of P changed and its digest recomputed",
       "inprocess",
       {},
       inproc({"--horizon", "0.01", "--trace", "{dir}/trace.csv", "--summary-json",
               "{dir}/summary.json"}),
       kUsage,
       "': expected S = B^T P^-1 (Eq. 9): ||S P - B^T|| / (||S|| ||P|| + ||B||), scaled <= "
       "1e-10",
       rehashed_digit_edit("P"),
       outputs_left,
       {},
       1.0},
      {"gains with one digit of P changed and its digest recomputed (plant_node)",
       "plant",
       {},
       plant({}),
       kUsage,
       "{dir}/gains.yaml: key 'S' = '",
       rehashed_digit_edit("P"),
       {},
       {},
       1.0},
      {"gains edited by hand: fly.sh's freshness check",
       "synthesis",
       {{"gains", "q: ", "q: 2"}},
       {"--check-fresh", gains, "--vehicle", "{dir}/vehicle.yaml", "--design", "{dir}/design.yaml"},
       fahv::app::kExitCheckNo,
       "{dir}/gains.yaml is not fresh: " + gains_digest_error},
      {"asmc_integral's reaching gain at a 0.1 s period: the controller's check in fahv_config",
       "config",
       {{"sim", "control_period_s: 0.001", "control_period_s: 0.1"},
        {"sim", "clock_period_s: 0.05", "clock_period_s: 0.1"}},
       {"check", sim, "--gains", gains, "--controller", "asmc_integral"},
       kUsage,
       "fahv_config: configuration error: {dir}/sim.yaml: key "
       "'controller.asmc_integral.reaching_gain_1_s': lambda * loop.control_period_s = 20 1/s * "
       "0.1 s: expected at most 1, i.e. reaching_gain_1_s <= 10 1/s at this control period"},
      {"gains edited by hand: the nodes' check in fahv_config",
       "config",
       {{"gains", "q: ", "q: 2"}},
       {"check", sim, "--gains", gains},
       kUsage,
       digest_tail},
      // --- unclear messages --------------------------------------------------------
      {"sim.yaml loop.horizon_s: a sequence",
       "inprocess",
       {{"sim", "horizon_s: 300.0", "horizon_s: [1, 2]"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.horizon_s' = '<sequence>': expected a number in "
                 "[1e-05, 3600] s"},
      {"sim.yaml loop.horizon_s: a map",
       "inprocess",
       {{"sim", "horizon_s: 300.0", "horizon_s: {a: 1}"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'loop.horizon_s' = '<map>': expected a number in [1e-05, "
                 "3600] s"},
      {"sim.yaml controller.name: a sequence",
       "inprocess",
       {{"sim", "name: asmc", "name: [asmc]"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'controller.name' = '<sequence>': expected a string"},
      {"sim.yaml: a sequence as a key",
       "inprocess",
       {{"sim", "loop:", "? [a, b]\n: 1\nloop:"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: a key at line 7 is a sequence: expected a plain name"},
      {"sim.yaml: not YAML",
       "inprocess",
       {{"sim", "loop:", "loop: [: :"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: not valid YAML at line "},
      {"sim.yaml: a garbage file (fly.sh)",
       "fly",
       {},
       {"case1", "--config", "{dir}/garbage.yaml", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fahv_config: configuration error: {dir}/garbage.yaml: the top level must be a mapping of "
       "keys to values",
       [](const fs::path& d) { write(d / "garbage.yaml", "\x01\x02 just some words\n"); },
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"fly.sh --horizon soon",
       "fly",
       {},
       {"case1", "--config", sim, "--horizon", "soon", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fahv_config: usage error: --horizon: 'soon': expected a finite number in [1e-05, 3600] s",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"fly.sh --horizon -5",
       "fly",
       {},
       {"case2", "--config", sim, "--horizon", "-5", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fahv_config: usage error: --horizon: '-5': expected a finite number in [1e-05, 3600] s",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      // Files that are no configuration at all, and YAML built to explode:
      // refused at once, naming the file, before a run folder exists.
      {"sim.yaml: nested YAML aliases (billion laughs) (fly.sh)",
       "fly",
       {},
       {"case1", "--config", "{dir}/lol.yaml", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fahv_config: configuration error: {dir}/lol.yaml: line 2, column 8: a YAML alias "
       "(*name); expected plain values (aliases are not accepted)",
       [](const fs::path& d) {
         std::string text = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
         for (char c = 'b'; c <= 'j'; ++c) {
           text += std::string(1, c) + ": &" + std::string(1, c) + " [";
           for (int k = 0; k < 10; ++k)
             text += std::string(k ? ", " : "") + "*" + std::string(1, c - 1);
           text += "]\n";
         }
         write(d / "lol.yaml", text);
       },
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"/dev/zero as the configuration (fly.sh)",
       "fly",
       {},
       {"case1", "--config", "/dev/zero", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fly: error: configuration file '/dev/zero' is not a regular file (a directory, device or "
       "FIFO)",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"/dev/zero as the gains file (fahv_inprocess)",
       "inprocess",
       {},
       {"--config", sim, "--gains", "/dev/zero", "--quiet", "--horizon", "0.01"},
       kUsage,
       cfg_err + "/dev/zero: is a character device; expected a regular file"},
      {"a FIFO as vehicle_file (fly.sh)",
       "fly",
       {{"sim", "vehicle_file: vehicle.yaml", "vehicle_file: fifo.yaml"}},
       {"case1", "--config", sim, "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fifo.yaml: is a FIFO (named pipe); expected a regular file",
       [](const fs::path& d) { ::mkfifo((d / "fifo.yaml").c_str(), 0600); },
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"a directory as vehicle_file (fly.sh)",
       "fly",
       {{"sim", "vehicle_file: vehicle.yaml", "vehicle_file: sub"}},
       {"case1", "--config", sim, "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "sub: is a directory; expected a regular file",
       [](const fs::path& d) { fs::create_directories(d / "sub"); },
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"a hex float: --set loop.horizon_s=0x1p4 (fahv_config)",
       "config",
       {},
       {"check", sim, "--set", "loop.horizon_s=0x1p4"},
       kUsage,
       "--set loop.horizon_s=0x1p4: key 'loop.horizon_s' = '0x1p4': expected a number in "
       "[1e-05, 3600] s"},
      {"fly.sh --domain 010 (octal to bash)",
       "fly",
       {},
       {"case1", "--config", sim, "--domain", "010", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fly: error: --domain '010': expected a decimal integer 0..232 (no leading zero)",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"fly.sh --domain 09 (a bash error before)",
       "fly",
       {},
       {"case1", "--config", sim, "--domain", "09", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fly: error: --domain '09': expected a decimal integer 0..232 (no leading zero)"},
      {"plant_node --domain 010 (octal to CLI11)",
       "plant",
       {},
       {"--config", sim, "--gains", gains, "--no-progress", "--domain", "010"},
       kUsage,
       "--domain: '010': expected a decimal integer in [0, 232]"},
      {"fly.sh --controller nope",
       "fly",
       {},
       {"case2", "--config", sim, "--controller", "nope", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fahv_config: configuration error: {dir}/sim.yaml: key 'controller.name' = 'nope': "
       "expected a registered controller: ",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"fly.sh --set of a vehicle key out of range",
       "fly",
       {},
       {"case2", "--config", sim, "--set", "vehicle.geometry.S=-4", "--out", "{dir}/run",
        "--no-plots"},
       kUsage,
       "fahv_config: configuration error: --set vehicle.geometry.S=-4: key 'geometry.S' = '-4': "
       "expected a number in [0.01, 10000] ft^2/ft",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"fly.sh --set of an unknown key",
       "fly",
       {},
       {"case2", "--config", sim, "--set", "loop.horizon=60", "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fahv_config: configuration error: --set loop.horizon=60: unknown key 'loop.horizon'",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      {"fly.sh with loop.horizon_s: 1e300",
       "fly",
       {{"sim", "horizon_s: 300.0", "horizon_s: 1e300"}},
       {"case1", "--config", sim, "--out", "{dir}/run", "--no-plots"},
       kUsage,
       "fahv_config: configuration error: {dir}/sim.yaml: key 'loop.horizon_s' = '1e300': "
       "expected a number in [1e-05, 3600] s",
       {},
       [](const fs::path& d) {
         return fs::exists(d / "run") ? std::string("a run folder was left") : std::string();
       }},
      // --- every other range -----------------------------------------------------
      sim_range("plant.alpha_limit_deg", "alpha_limit_deg: 30.0", "180", "[1, 90] deg"),
      sim_range("plant.cvode.rtol", "rtol: 1.0e-8", "0.5", "[1e-14, 0.01] (relative tolerance)"),
      sim_range("plant.cvode.atol.h", "h: 1.0e-7", "1e10", "[1e-20, 1] (in the state's unit)"),
      {"sim.yaml plant.cvode.max_steps: 0",
       "inprocess",
       {{"sim", "max_steps: 20000", "max_steps: 0"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'plant.cvode.max_steps' = '0': expected an integer in [1, "
                 "10000000]"},
      sim_range("plant.cvode.max_step_s", "max_step_s: 0.0", "1e9", "[0, 1] s (0 = no limit)"),
      {"sim.yaml plant.erk.substeps: 1e6",
       "inprocess",
       {{"sim", "substeps: 1 ", "substeps: 1000000 "}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'plant.erk.substeps' = '1000000': expected an integer in "
                 "[1, 1000]"},
      sim_range("plant.uncertainty.CL_alpha", "CL_alpha: 1.0", "3",
                "[0.5, 1.5] (multiplier, 1 = nominal)"),
      {"sim.yaml plant.disturbance.V.amplitude: 1e30",
       "inprocess",
       {{"sim", "amplitude: 5.0", "amplitude: 1e30"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'plant.disturbance.V.amplitude' = '1e30': expected a number "
                 "in [-10000, 10000] (in its unit)"},
      {"sim.yaml plant.disturbance.h.omega_rad_s: 1e9",
       "inprocess",
       {{"sim", "amplitude: 2.0, unit: ft/s,    omega_rad_s: 1.0",
         "amplitude: 2.0, unit: ft/s,    omega_rad_s: 1e9"}},
       inproc({}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'plant.disturbance.h.omega_rad_s' = '1e9': expected a "
                 "number in [0, 1000] rad/s"},
      sim_range("reference.prefilter.zeta", "zeta: 0.95", "0", "[0.01, 100] (damping ratio)"),
      sim_range("reference.prefilter.omega_n_rad_s", "omega_n_rad_s: 0.03", "1000",
                "[0.0001, 10] rad/s"),
      sim_range("reference.case1.climb_ft", "climb_ft: 10000.0", "1e7", "[-50000, 50000] ft"),
      sim_range("reference.case1.qbar_psf", "qbar_psf: 2000.0", "0", "[10, 100000] lbf/ft^2"),
      sim_range("reference.case2.step_V_ft_s", "step_V_ft_s: 1000.0", "-1e6", "[-5000, 5000] ft/s"),
      sim_range("controller.saturation.Phi_max", "Phi_max: 1.5", "100",
                "[0, 10] (fuel-to-air ratio)"),
      sim_range("controller.saturation.delta_e_min_deg", "delta_e_min_deg: -30.0", "-1000",
                "[-90, 90] deg"),
      {"sim.yaml controller.asmc.q: -1",
       "inprocess",
       {{"sim", "asmc: {}", "asmc: {q: -1}"}},
       inproc({"--horizon", "0.01"}),
       kUsage,
       cfg_err + "{dir}/sim.yaml: key 'controller.asmc.q' = '-1': expected a number in [0, "
                 "1e+06] (adaptive gain)"},
      vehicle_range("mass_properties.m", "m: 300.0", "0", "[1, 1e+06] slug/ft"),
      vehicle_range("mass_properties.m", "m: 300.0", "1e30", "[1, 1e+06] slug/ft"),
      vehicle_range("environment.rho0", "rho0: 6.7429e-5", "10", "[1e-12, 1] slug/ft^3"),
      vehicle_range("environment.hs", "hs: 21358.0", "0", "[100, 1e+06] ft"),
      vehicle_range("aerodynamics.CL_alpha", "CL_alpha: 4.6773", "1e10",
                    "[-1000, 1000] (per rad^n)"),
      vehicle_range("elastic.omega1", "omega1: 16.5", "0", "[0.01, 10000] rad/s"),
      vehicle_range("elastic.zeta1", "zeta1: 0.02", "-1", "[0, 10] (damping ratio)"),
      vehicle_range("propulsion.beta1", "beta1: -3.7693e5", "1e300",
                    "[-1e+09, 1e+09] lbf/ft/rad^n"),
      design_range("trim.V_ft_s", "V_ft_s: 7702.0808", "1e9", "[100, 30000] ft/s"),
      design_range("trim.h_ft", "h_ft: 85000.0", "-1", "[0, 300000] ft"),
      design_range("trim.gamma_deg", "gamma_deg: 0.0", "90", "[-45, 45] deg"),
      {"design.yaml trim.bounds.alpha_deg: [-100, 10]",
       "synthesis",
       {{"design", "alpha_deg: [-10.0, 10.0]", "alpha_deg: [-100, 10]"}},
       synth,
       kUsage,
       cfg_err + "{dir}/design.yaml: key 'trim.bounds.alpha_deg[0]' = '-100': expected a number "
                 "in [-45, 45] deg"},
      design_range("trim.residual_tolerance", "residual_tolerance: 1.0e-9", "1",
                   "[1e-15, 0.01] 1/s"),
      design_range("scaling.state.h", "h: 500.0", "0", "[1e-12, 1e+12] (in the state's unit)"),
      design_range("adaptive.q", "q: 0.001", "-1", "[0, 1e+06] (adaptive gain)"),
      design_range("adaptive.delta", "delta: 10.0", "0", "[1e-09, 1e+06] (boundary layer)"),
      {"synthesis_tool --V inf",
       "synthesis",
       {},
       {"--V", "inf", "--out", "{dir}/g.yaml"},
       kUsage,
       "synthesis_tool: usage error: --V: 'inf': expected a finite number in [100, 30000] ft/s"},
      {"synthesis_tool --h nan",
       "synthesis",
       {},
       {"--h", "nan", "--out", "{dir}/g.yaml"},
       kUsage,
       "synthesis_tool: usage error: --h: 'nan': expected a finite number in [0, 300000] ft"},
      campaign_range("horizon_s", "horizon_s: 5.0", "1e9", "[0.001, 3600] s"),
      campaign_range("pass.max_abs_e_h_ft", "max_abs_e_h_ft: 200.0", "0", "[1e-09, 1e+06] ft"),
      {"campaign box.CL_alpha: 0.9",
       "campaign",
       {{"campaign", "pass:", "box: {CL_alpha: 0.9}\npass:"}},
       campaign,
       kUsage,
       "{dir}/campaigns/smoke.yaml: key 'box.CL_alpha' = '0.9': expected a number in [0, 0.5] "
       "(fraction)"},
      {"campaign monte_carlo.draws: 0",
       "campaign",
       {{"campaign", "draws: 6", "draws: 0"}},
       campaign,
       kUsage,
       "{dir}/campaigns/smoke.yaml: key 'monte_carlo.draws' = '0': expected an integer in [1, "
       "10000000]"},
      {"fahv_campaign --jobs 0",
       "campaign",
       {},
       {"{dir}/campaigns/smoke.yaml", "--gains", gains, "--jobs", "0"},
       kUsage,
       "fahv_campaign: usage error: --jobs: Value 0 not in range 1 to 4096"},
      {"fahv_model_report --point --V nan",
       "report",
       {},
       {"--point", "--V", "nan"},
       kUsage,
       "fahv_model_report: usage error: --V: 'nan': expected a finite number in [1, 100000] ft/s"},
      {"--domain 999",
       "plant",
       {},
       plant({"--domain", "999"}),
       kUsage,
       "plant_node: usage error: --domain: Value 999 not in range 0 to 232"},
      {"ROS_DOMAIN_ID=abc",
       "recorder",
       {},
       {"--out", "{dir}/r.mcap"},
       kUsage,
       "recorder_node: usage error: ROS_DOMAIN_ID: 'abc': expected an integer in [0, 232]",
       {},
       {},
       {"ROS_DOMAIN_ID=abc"}},
  };
  return t;
}

class BadInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::random_device rd;
    root_ = fs::temp_directory_path() / ("fahv_bad_inputs_" + std::to_string(rd() % 1000000));
    fs::remove_all(root_);
    fs::create_directories(root_ / "base" / "campaigns");
    for (const char* f : {"sim.yaml", "vehicle.yaml", "design.yaml"})
      fs::copy_file(fs::path(FAHV_CONFIG_DIR) / f, root_ / "base" / f);
    fs::copy_file(fs::path(FAHV_CONFIG_DIR) / "campaigns" / "smoke.yaml",
                  root_ / "base" / "campaigns" / "smoke.yaml");
    ChildProcess synth(
        "synthesis_tool",
        {FAHV_SYNTHESIS_TOOL, "--quiet", "--vehicle", (root_ / "base" / "vehicle.yaml").string(),
         "--design", (root_ / "base" / "design.yaml").string(), "--out",
         (root_ / "base" / "gains.yaml").string()},
        root_ / "synthesis.log");
    const auto code = synth.wait_for(std::chrono::seconds(120));
    ASSERT_EQ(code, 0) << read(root_ / "synthesis.log");
    g_sample = root_ / "sample.mcap";
    fahv::recording::McapWriter writer(g_sample);
    fahv::recording::testing::SyntheticRun run(writer);
    for (std::uint64_t k = 0; k < 500; ++k) run.step(k);
    writer.close();
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path root_;
};
fs::path BadInputs::root_;

// Runs one row in its own folder; returns the program's exit code and output.
std::pair<int, std::string> run_case(const Case& c, const fs::path& dir) {
  std::vector<std::string> argv;
  const std::string exe = program_path(c.program);
  std::string fsize_kib;
  for (const auto& e : c.env)
    if (e.rfind("FAHV_TEST_FSIZE_KIB=", 0) == 0) fsize_kib = e.substr(20);
  if (c.program == "fly") {
    argv = {"/bin/bash", exe};
  } else if (!fsize_kib.empty()) {
    // A full disk, as a file-size limit: SIGXFSZ ignored, so writes fail
    // with EFBIG as they would with ENOSPC.
    argv = {"/bin/bash", "-c", "trap '' XFSZ; ulimit -f " + fsize_kib + "; exec \"$0\" \"$@\"",
            exe};
  } else {
    argv = {exe};
  }
  for (const auto& a : c.args) argv.push_back(replace_all(a, "{dir}", dir.string()));
  std::vector<std::string> saved;
  for (const auto& e : c.env) {
    if (e.rfind("FAHV_TEST_", 0) == 0) continue;
    const auto eq = e.find('=');
    ::setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
    saved.push_back(e.substr(0, eq));
  }
  const fs::path log = dir / "output.log";
  int code = -1;
  {
    ChildProcess p(c.program, argv, log);
    const auto r = p.wait_for(std::chrono::seconds(60));
    code = r ? *r : -2;  // -2: still running after 60 s (a silent acceptance)
  }
  for (const auto& n : saved) ::unsetenv(n.c_str());
  return {code, read(log)};
}

TEST_F(BadInputs, EveryInputOfTheTableGivesItsError) {
  ::setenv("FAHV_BUILD_DIR", FAHV_BINARY_DIR, 1);
  ::unsetenv("ROS_DOMAIN_ID");
  const auto cases = table();
  int tried = 0, clear = 0, crashes = 0, silent = 0, wrong = 0;
  int index = 0;
  for (const Case& c : cases) {
    ++tried;
    const fs::path dir = root_ / ("case" + std::to_string(index++));
    fs::copy(root_ / "base", dir, fs::copy_options::recursive);
    for (const Edit& e : c.edits) {
      const fs::path f = file_of(dir, e.file);
      std::string text = read(f);
      const auto pos = text.find(e.from);
      ASSERT_NE(pos, std::string::npos) << c.input << ": '" << e.from << "' not in " << f;
      text.replace(pos, e.from.size(), e.to);
      write(f, text);
    }
    if (c.prepare) c.prepare(dir);
    const auto t0 = std::chrono::steady_clock::now();
    const auto [code, out] = run_case(c, dir);
    const double took_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (c.within_s > 0.0) {
      std::printf("  %s: refused in %.3f s\n", c.input.c_str(), took_s);
      EXPECT_LT(took_s, c.within_s) << c.input;
    }
    const std::string expected = replace_all(c.error, "{dir}", dir.string());
    const std::string afterwards = c.after ? c.after(dir) : std::string();
    if (code >= 128 || code < 0) {
      ++crashes;
    } else if (code == 0 || code == -2) {
      ++silent;
    } else if (code == c.code && out.find(expected) != std::string::npos && afterwards.empty() &&
               (c.within_s <= 0.0 || took_s < c.within_s)) {
      ++clear;
    } else {
      ++wrong;
    }
    EXPECT_EQ(code, c.code) << c.input << "\n" << out;
    EXPECT_NE(out.find(expected), std::string::npos)
        << c.input << "\nexpected: " << expected << "\nprinted:  " << out;
    EXPECT_EQ(afterwards, "") << c.input;
  }
  std::printf(
      "bad inputs: tried %d, clear errors %d, crashes %d, silent acceptances %d, other "
      "errors %d\n",
      tried, clear, crashes, silent, wrong);
  EXPECT_EQ(crashes, 0);
  EXPECT_EQ(silent, 0);
  EXPECT_EQ(clear, tried);
}

}  // namespace

namespace {

// fly.sh's freshness check is the nodes' rule: a cached gains file edited by
// hand is stale, so fly.sh synthesizes again instead of saying "up to date".
// fly.sh runs on a build folder of links to the real programs, with its own
// gains cache (DDS domain 204).
TEST(FlyGainsCache, HandEditedCacheIsSynthesizedAgain) {
  std::random_device rd;
  const fs::path root =
      fs::temp_directory_path() / ("fahv_fly_cache_" + std::to_string(rd() % 1000000));
  fs::remove_all(root);
  const fs::path build = root / "build";
  for (const std::string exe : {"bin/plant_node", "bin/reference_node", "bin/controller_node",
                                "bin/synthesis_tool", "bin/fahv_config"}) {
    fs::create_directories((build / exe).parent_path());
    fs::create_symlink(fs::path(FAHV_BINARY_DIR) / exe, build / exe);
  }
  fs::create_directories(build / "gains");
  const fs::path cache = build / "gains" / "gains.yaml";
  {
    ChildProcess synth("synthesis_tool", {FAHV_SYNTHESIS_TOOL, "--quiet", "--out", cache.string()},
                       root / "synthesis.log");
    ASSERT_EQ(synth.wait_for(std::chrono::seconds(120)), 0) << read(root / "synthesis.log");
  }
  std::string text = read(cache);
  text.replace(text.find("\nq: ") + 4, 1, "9");  // q 0.001 -> 9.001
  write(cache, text);

  ::setenv("FAHV_BUILD_DIR", build.c_str(), 1);
  const fs::path log = root / "fly.log";
  std::optional<int> code;
  {
    ChildProcess fly(
        "fly.sh",
        {"/bin/bash", FAHV_SOURCE_DIR "/scripts/fly.sh", "case1", "--horizon", "0.2", "--no-record",
         "--no-plots", "--domain", "204", "--out", (root / "run").string()},
        log);
    code = fly.wait_for(std::chrono::seconds(120));
  }
  ::setenv("FAHV_BUILD_DIR", FAHV_BINARY_DIR, 1);
  const std::string out = read(log);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("fly: synthesizing gains (missing or stale)"), std::string::npos) << out;
  EXPECT_EQ(out.find("gains up to date"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(root / "run" / "FAILED")) << out;
  EXPECT_NE(read(cache), text);  // the edited cache was replaced
  if (!::testing::Test::HasFailure()) fs::remove_all(root);
}

}  // namespace
