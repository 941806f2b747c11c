#include "fahv/flight/trace.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fahv::flight {

TraceWriter::TraceWriter(const std::filesystem::path& file) : file_(file) {
  f_ = std::fopen(file.c_str(), "w");
  if (!f_) throw std::runtime_error(file.string() + ": cannot open the trace file for writing");
  std::fputs("step,t", f_);
  for (auto n : model::kStateNames)
    std::fprintf(f_, ",x.%.*s", static_cast<int>(n.size()), n.data());
  std::fputs(",u_applied.Phi,u_applied.delta_e,r.V_ref,r.h_ref", f_);
  for (auto n : model::kStateNames)
    std::fprintf(f_, ",xm.%.*s", static_cast<int>(n.size()), n.data());
  std::fputs(",u.Phi,u.delta_e,s.1,s.2,rho_hat\n", f_);
}

TraceWriter::~TraceWriter() {
  if (f_) std::fclose(f_);  // an unwinding flight: its error is already on its way
}

void TraceWriter::close() {
  if (!f_) return;
  // The last rows are in the stdio buffer: their write can fail here too.
  const bool flushed = std::fflush(f_) == 0 && !std::ferror(f_);
  int err = flushed ? 0 : errno;
  if (std::fclose(f_) != 0 && err == 0) err = errno;
  f_ = nullptr;
  if (err != 0) fail(err);
}

void TraceWriter::fail(int err) const {
  throw std::runtime_error(file_.string() + ": write failed (" + std::strerror(err) +
                           "); the rows before the failure are in the file");
}

void TraceWriter::write(const StateSample& x, const ReferenceSample& r, const ControlSample* u) {
  if (!f_) throw std::runtime_error(file_.string() + ": trace already closed");
  std::fprintf(f_, "%llu,%.17g", static_cast<unsigned long long>(x.step), x.t);
  for (int i = 0; i < model::kNumStates; ++i) std::fprintf(f_, ",%.17g", x.x(i));
  std::fprintf(f_, ",%.17g,%.17g,%.17g,%.17g", x.u(0), x.u(1), r.r(0), r.r(1));
  for (int i = 0; i < model::kNumStates; ++i) std::fprintf(f_, ",%.17g", r.xm(i));
  if (u) {
    std::fprintf(f_, ",%.17g,%.17g,%.17g,%.17g,%.17g\n", u->u(0), u->u(1), u->s(0), u->s(1),
                 u->rho_hat);
  } else {
    std::fputs(",nan,nan,nan,nan,nan\n", f_);
  }
  if (std::ferror(f_)) fail(errno);  // ENOSPC on a full disk, EIO, ...
}

Trace read_trace(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the trace file");
  Trace t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty trace");
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) row.push_back(std::strtod(c.c_str(), nullptr));
    if (row.size() != t.columns.size()) {
      throw std::runtime_error(file.string() + ": line " + std::to_string(n) + " has " +
                               std::to_string(row.size()) + " fields, expected " +
                               std::to_string(t.columns.size()));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace fahv::flight
