// write_gains / read_gains (gains.hpp): one YAML file, schema fahvsim.gains/1,
// every number at %.17g so that reading gives back the same bits.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "fahv/config/input_file.hpp"
#include "fahv/config/yaml_reader.hpp"
#include "fahv/gains/file_hash.hpp"
#include "fahv/gains/gains.hpp"
#include "fahv/gains/gains_check.hpp"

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

// The fields of a gains file are listed once (core_fields, integral_fields)
// and walked by Writer (the file's text, comments included) or Reader.
enum class Bound { positive, non_negative };

struct Writer {
  std::ostream& os;
  template <typename V>
  void vector(const char* key, const V& v, const char* comment, bool /*positive_entries*/ = false) {
    put_vector(os, key, v, comment);
  }
  template <typename M>
  void matrix(const char* key, const M& m, const char* comment) {
    put_matrix(os, key, m, comment);
  }
  void number(const char* key, double v, Bound, const char* comment) {
    os << key << ": " << num(v) << "  # " << comment << "\n";
  }
};

struct Reader {
  const config::Section& s;
  template <typename V>
  void vector(const char* key, V& v, const char*, bool positive_entries = false) {
    v = read_vector<V>(s, key);
    for (Eigen::Index i = 0; positive_entries && i < v.size(); ++i)
      if (!(v(i) > 0)) s.fail(key, num(v(i)), "positive entries");
  }
  template <typename M>
  void matrix(const char* key, M& m, const char*) {
    m = read_matrix<M>(s, key);
  }
  void number(const char* key, double& v, Bound b, const char*) {
    v = b == Bound::positive ? s.positive(key) : s.non_negative(key);
  }
};

// G: Gains (reading) or const Gains (writing).
template <typename Visit, typename G>
void core_fields(Visit&& v, G& g) {
  v.vector("x_trim", g.x_trim,
           "h ft, V ft/s, alpha rad, theta rad, Q rad/s, eta1, eta1_dot 1/s, eta2, eta2_dot 1/s");
  v.vector("u_trim", g.u_trim, "Phi -, delta_e rad");
  v.vector("state_scale", g.state_scale, "Dx diagonal, units of the states", true);
  v.vector("input_scale", g.input_scale, "Du diagonal, units of the inputs", true);
  v.matrix("A", g.A, "A (9x9), df/dx at the trim (Eq. 2)");
  v.matrix("B", g.B, "B (9x2), df/du at the trim (Eq. 2)");
  v.matrix("C", g.C, "C (2x9), y = [V, h]");
  v.matrix("M", g.M, "M (2x9), A - Am = B M (Assumption 3)");
  v.matrix("G", g.G, "G (2x2), Bm = B G, unit steady-state gain");
  v.matrix("Am", g.Am, "Am (9x9), reference model (Eq. 4)");
  v.matrix("Bm", g.Bm, "Bm (9x2), reference model (Eq. 4)");
  v.matrix("P", g.P, "P (9x9) > 0 of Theorem 1, physical units (P = Dx P_bar Dx)");
  v.number("mu", g.mu, Bound::positive, "1/epsilon of the LMI");
  v.number("r", g.r, Bound::positive, "robustness bound used, ||psi|| <= r ||e|| (scaled norm)");
  v.number("r_margin", g.r_margin, Bound::positive, "largest feasible r (bisection)");
  v.matrix("S", g.S, "S (2x9) = B^T P^-1, sliding surface s = S e (Eq. 9)");
  v.matrix("SB_inv", g.SB_inv, "(S B)^-1 (2x2)");
  v.matrix("SB_inv_S_Am", g.SB_inv_S_Am, "(S B)^-1 S Am (2x9), Eq. 24");
  v.number("S_norm", g.S_norm, Bound::positive, "||S diag(state_scale)||_2");
  v.number("q", g.q, Bound::non_negative, "adaptive gain, Eq. 25");
  v.number("delta", g.delta, Bound::positive, "boundary layer, Remark 3");
}

template <typename Visit, typename I>
void integral_fields(Visit&& v, I& ig) {
  v.vector("integral_scale", ig.integral_scale, "of zeta: V integral ft, h integral ft*s", true);
  v.matrix("K", ig.K, "K (2x11), augmented LQR, Abar - Am = Bbar K");
  v.matrix("Am", ig.Am, "Am (11x11) = Abar - Bbar K, Abar = [Am 0; C 0]");
  v.matrix("P", ig.P, "P (11x11) > 0 of Theorem 1 on (Am, Bbar), physical units");
  v.number("mu", ig.mu, Bound::positive, "1/epsilon of the LMI");
  v.number("r", ig.r, Bound::positive, "robustness bound used (scaled norm)");
  v.number("r_margin", ig.r_margin, Bound::positive, "largest feasible r (bisection)");
  v.matrix("S", ig.S, "S (2x11) = Bbar^T P^-1, s = S e_a");
  v.matrix("SB_inv", ig.SB_inv, "(S Bbar)^-1 (2x2)");
  v.matrix("SB_inv_S_Am", ig.SB_inv_S_Am, "(S Bbar)^-1 S Am (2x11)");
  v.number("S_norm", ig.S_norm, Bound::positive, "||S diag(state_scale, integral_scale)||_2");
  v.number("q", ig.q, Bound::non_negative, "adaptive gain");
  v.number("delta", ig.delta, Bound::positive, "boundary layer");
}

// The asmc_integral section, indented under `asmc_integral:`.
void put_integral(std::ostream& out, const IntegralGains& ig) {
  std::ostringstream os;
  integral_fields(Writer{os}, ig);
  out << "# The integral-augmented design of asmc_integral (e_a = [x - xm; integrals of V, h "
         "errors]).\nasmc_integral:\n";
  std::istringstream lines(os.str());
  for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
}

IntegralGains read_integral(const config::Section& s) {
  IntegralGains ig;
  integral_fields(Reader{s}, ig);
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
  core_fields(Writer{os}, g);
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
    int err = ok ? 0 : errno;
    if (std::fclose(f) != 0 && err == 0) err = errno;
    if (err != 0 || !ok) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(tmp.string() + ": write failed (" + std::strerror(err) + ")");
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
  const std::string text = config::read_input_file(file);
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
  core_fields(Reader{s}, g);
  if (const auto ig = s.optional_section("asmc_integral")) g.integral = read_integral(*ig);
  g.content_sha256 = s.string(kContentDigestKey);
  s.finish();
  if (g.content_sha256 != actual) {
    s.fail(kContentDigestKey, g.content_sha256,
           "the SHA-256 of the file's content above it, which is " + actual +
               ": the file was edited by hand or damaged; run synthesis_tool again");
  }
  // The digest says the bytes are those hashed; the mathematics says they are
  // gains: a file edited and re-hashed is refused here.
  check_relations(g, file.string());
  return g;
}

}  // namespace fahv::gains
