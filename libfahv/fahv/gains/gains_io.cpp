// write_gains / read_gains (gains.hpp): one YAML file, schema fahvsim.gains/1,
// every number at %.17g so that reading gives back the same bits.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "fahv/config/yaml_reader.hpp"
#include "fahv/gains/file_hash.hpp"
#include "fahv/gains/gains.hpp"

namespace fahv::gains {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) throw std::runtime_error("write_gains: non-finite value");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

template <typename Derived>
void put_vector(std::ostream& os, const std::string& key, const Eigen::MatrixBase<Derived>& v,
                const std::string& comment) {
  os << key << ": [";
  for (Eigen::Index i = 0; i < v.size(); ++i) os << (i ? ", " : "") << num(v(i));
  os << "]  # " << comment << "\n";
}

template <typename Derived>
void put_matrix(std::ostream& os, const std::string& key, const Eigen::MatrixBase<Derived>& m,
                const std::string& comment) {
  os << "# " << comment << "\n" << key << ":\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    os << "  - [";
    for (Eigen::Index j = 0; j < m.cols(); ++j) os << (j ? ", " : "") << num(m(i, j));
    os << "]\n";
  }
}

void put_map(std::ostream& os, const std::string& key,
             const std::map<std::string, std::string>& m) {
  os << key << ":" << (m.empty() ? " {}" : "") << "\n";
  for (const auto& [k, v] : m) os << "  " << quoted(k) << ": " << quoted(v) << "\n";
}

template <typename Vec>
Vec read_vector(const config::Section& s, const std::string& key) {
  const auto v = s.numbers(key, static_cast<std::size_t>(Vec::RowsAtCompileTime));
  Vec out;
  for (Eigen::Index i = 0; i < out.size(); ++i) out(i) = v[static_cast<std::size_t>(i)];
  return out;
}

template <typename Mat>
Mat read_matrix(const config::Section& s, const std::string& key) {
  return s.matrix(key, Mat::RowsAtCompileTime, Mat::ColsAtCompileTime);
}

std::map<std::string, std::string> read_string_map(const config::Section& parent,
                                                   const std::string& key) {
  std::map<std::string, std::string> out;
  const config::Section s = parent.section(key);
  for (const auto& k : s.keys()) out[k] = s.string(k);
  s.finish();
  return out;
}

// The asmc_integral section, indented under `asmc_integral:`.
void put_integral(std::ostream& out, const IntegralGains& ig) {
  std::ostringstream os;
  put_vector(os, "integral_scale", ig.integral_scale, "of zeta: V integral ft, h integral ft*s");
  put_matrix(os, "K", ig.K, "K (2x11), augmented LQR, Abar - Am = Bbar K");
  put_matrix(os, "Am", ig.Am, "Am (11x11) = Abar - Bbar K, Abar = [Am 0; C 0]");
  put_matrix(os, "P", ig.P, "P (11x11) > 0 of Theorem 1 on (Am, Bbar), physical units");
  os << "mu: " << num(ig.mu) << "  # 1/epsilon of the LMI\n";
  os << "r: " << num(ig.r) << "  # robustness bound used (scaled norm)\n";
  os << "r_margin: " << num(ig.r_margin) << "  # largest feasible r (bisection)\n";
  put_matrix(os, "S", ig.S, "S (2x11) = Bbar^T P^-1, s = S e_a");
  put_matrix(os, "SB_inv", ig.SB_inv, "(S Bbar)^-1 (2x2)");
  put_matrix(os, "SB_inv_S_Am", ig.SB_inv_S_Am, "(S Bbar)^-1 S Am (2x11)");
  os << "S_norm: " << num(ig.S_norm) << "  # ||S diag(state_scale, integral_scale)||_2\n";
  os << "q: " << num(ig.q) << "  # adaptive gain\n";
  os << "delta: " << num(ig.delta) << "  # boundary layer\n";
  out << "# The integral-augmented design of asmc_integral (e_a = [x - xm; integrals of V, h "
         "errors]).\nasmc_integral:\n";
  std::istringstream lines(os.str());
  for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
}

IntegralGains read_integral(const config::Section& s) {
  IntegralGains ig;
  ig.integral_scale = read_vector<IntegralVector>(s, "integral_scale");
  for (int i = 0; i < kNumIntegrals; ++i)
    if (!(ig.integral_scale(i) > 0))
      s.fail("integral_scale", num(ig.integral_scale(i)), "positive entries");
  ig.K = read_matrix<AugSurface>(s, "K");
  ig.Am = read_matrix<AugMatrix>(s, "Am");
  ig.P = read_matrix<AugMatrix>(s, "P");
  ig.mu = s.positive("mu");
  ig.r = s.positive("r");
  ig.r_margin = s.positive("r_margin");
  ig.S = read_matrix<AugSurface>(s, "S");
  ig.SB_inv = read_matrix<InputSquare>(s, "SB_inv");
  ig.SB_inv_S_Am = read_matrix<AugSurface>(s, "SB_inv_S_Am");
  ig.S_norm = s.positive("S_norm");
  ig.q = s.non_negative("q");
  ig.delta = s.positive("delta");
  s.finish();
  return ig;
}

}  // namespace

void write_gains(const Gains& g, const std::filesystem::path& file) {
  std::ostringstream os;
  os << "# Controller gains of fahvsim, written by synthesis_tool (method.md §3-6).\n"
        "# Physical units (ft, ft/s, rad, s), deviation coordinates about the trim,\n"
        "# except state_scale/input_scale (x_bar = x ./ state_scale). Do not edit.\n";
  os << "schema: " << quoted(g.schema) << "\n";
  os << "created_utc: " << quoted(g.created_utc) << "\n";
  put_map(os, "inputs", g.inputs);
  put_map(os, "statuses", g.statuses);
  os << "checks:" << (g.checks.empty() ? " {}" : "") << "\n";
  for (const auto& [k, v] : g.checks) os << "  " << quoted(k) << ": " << num(v) << "\n";
  put_vector(os, "x_trim", g.x_trim,
             "h ft, V ft/s, alpha rad, theta rad, Q rad/s, eta1, eta1_dot 1/s, eta2, eta2_dot 1/s");
  put_vector(os, "u_trim", g.u_trim, "Phi -, delta_e rad");
  put_vector(os, "state_scale", g.state_scale, "Dx diagonal, units of the states");
  put_vector(os, "input_scale", g.input_scale, "Du diagonal, units of the inputs");
  put_matrix(os, "A", g.A, "A (9x9), df/dx at the trim (Eq. 2)");
  put_matrix(os, "B", g.B, "B (9x2), df/du at the trim (Eq. 2)");
  put_matrix(os, "C", g.C, "C (2x9), y = [V, h]");
  put_matrix(os, "M", g.M, "M (2x9), A - Am = B M (Assumption 3)");
  put_matrix(os, "G", g.G, "G (2x2), Bm = B G, unit steady-state gain");
  put_matrix(os, "Am", g.Am, "Am (9x9), reference model (Eq. 4)");
  put_matrix(os, "Bm", g.Bm, "Bm (9x2), reference model (Eq. 4)");
  put_matrix(os, "P", g.P, "P (9x9) > 0 of Theorem 1, physical units (P = Dx P_bar Dx)");
  os << "mu: " << num(g.mu) << "  # 1/epsilon of the LMI\n";
  os << "r: " << num(g.r) << "  # robustness bound used, ||psi|| <= r ||e|| (scaled norm)\n";
  os << "r_margin: " << num(g.r_margin) << "  # largest feasible r (bisection)\n";
  put_matrix(os, "S", g.S, "S (2x9) = B^T P^-1, sliding surface s = S e (Eq. 9)");
  put_matrix(os, "SB_inv", g.SB_inv, "(S B)^-1 (2x2)");
  put_matrix(os, "SB_inv_S_Am", g.SB_inv_S_Am, "(S B)^-1 S Am (2x9), Eq. 24");
  os << "S_norm: " << num(g.S_norm) << "  # ||S diag(state_scale)||_2\n";
  os << "q: " << num(g.q) << "  # adaptive gain, Eq. 25\n";
  os << "delta: " << num(g.delta) << "  # boundary layer, Remark 3\n";
  if (g.integral) put_integral(os, *g.integral);
  std::string text = os.str();
  text += std::string(kContentDigestKey) + ": " + quoted(sha256_text(text)) +
          "  # SHA-256 of every byte above this line\n";

  // Atomic: write a temporary file in the same folder, flush, rename.
  const std::filesystem::path dir =
      file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  std::random_device rd;
  const std::filesystem::path tmp = dir / ("." + file.filename().string() + ".tmp." +
                                           std::to_string(getpid()) + "." + std::to_string(rd()));
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error(tmp.string() + ": cannot create temporary gains file");
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                    std::fflush(f) == 0 && fsync(fileno(f)) == 0;
    if (std::fclose(f) != 0 || !ok) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(tmp.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(file.string() +
                             ": cannot rename the temporary file into place: " + ec.message());
  }
}

Gains read_gains(const std::filesystem::path& file) {
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw config::ConfigError(file.string() + ": cannot open the file for reading");
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  // The digest line must be the file's last line; everything before it is hashed.
  const std::string marker = std::string("\n") + kContentDigestKey + ":";
  const auto at = text.rfind(marker);
  const auto line_end = at == std::string::npos ? at : text.find('\n', at + 1);
  if (at == std::string::npos || line_end == std::string::npos || line_end + 1 != text.size()) {
    throw config::ConfigError(
        file.string() + ": key '" + kContentDigestKey +
        "': missing as the last line (the file is cut short, was edited, or was written by an "
        "older synthesis_tool); expected the digest line synthesis_tool writes: run "
        "synthesis_tool again");
  }
  const std::string actual = sha256_text(std::string_view(text).substr(0, at + 1));
  const config::Section s = config::Section::from_string(text, file.string());
  Gains g;
  g.schema = s.string("schema");
  if (g.schema != kGainsSchema) s.fail("schema", g.schema, std::string("'") + kGainsSchema + "'");
  g.created_utc = s.string("created_utc");
  g.inputs = read_string_map(s, "inputs");
  g.statuses = read_string_map(s, "statuses");
  {
    const config::Section c = s.section("checks");
    for (const auto& k : c.keys()) g.checks[k] = c.number(k);
    c.finish();
  }
  g.x_trim = read_vector<model::State>(s, "x_trim");
  g.u_trim = read_vector<model::Input>(s, "u_trim");
  g.state_scale = read_vector<model::State>(s, "state_scale");
  g.input_scale = read_vector<model::Input>(s, "input_scale");
  for (int i = 0; i < model::kNumStates; ++i)
    if (!(g.state_scale(i) > 0)) s.fail("state_scale", num(g.state_scale(i)), "positive entries");
  for (int i = 0; i < model::kNumInputs; ++i)
    if (!(g.input_scale(i) > 0)) s.fail("input_scale", num(g.input_scale(i)), "positive entries");
  g.A = read_matrix<model::StateMatrix>(s, "A");
  g.B = read_matrix<model::InputMatrix>(s, "B");
  g.C = read_matrix<model::OutputMatrix>(s, "C");
  g.M = read_matrix<FeedbackMatrix>(s, "M");
  g.G = read_matrix<InputSquare>(s, "G");
  g.Am = read_matrix<model::StateMatrix>(s, "Am");
  g.Bm = read_matrix<model::InputMatrix>(s, "Bm");
  g.P = read_matrix<model::StateMatrix>(s, "P");
  g.mu = s.positive("mu");
  g.r = s.positive("r");
  g.r_margin = s.positive("r_margin");
  g.S = read_matrix<SurfaceMatrix>(s, "S");
  g.SB_inv = read_matrix<InputSquare>(s, "SB_inv");
  g.SB_inv_S_Am = read_matrix<SurfaceMatrix>(s, "SB_inv_S_Am");
  g.S_norm = s.positive("S_norm");
  g.q = s.non_negative("q");
  g.delta = s.positive("delta");
  if (const auto ig = s.optional_section("asmc_integral")) g.integral = read_integral(*ig);
  g.content_sha256 = s.string(kContentDigestKey);
  s.finish();
  if (g.content_sha256 != actual) {
    s.fail(kContentDigestKey, g.content_sha256,
           "the SHA-256 of the file's content above it, which is " + actual +
               ": the file was edited by hand or damaged; run synthesis_tool again");
  }
  return g;
}

}  // namespace fahv::gains
