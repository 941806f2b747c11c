// format_report: the staged human-readable report of synthesis_tool.
#include <cstdio>
#include <sstream>
#include <string>

#include "fahv/model/vehicle_model.hpp"
#include "fahv/synthesis/pipeline.hpp"

namespace fahv::synthesis {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string complex_str(std::complex<double> z) {
  char buf[64];
  if (z.imag() == 0.0)
    std::snprintf(buf, sizeof buf, "%.6g", z.real());
  else
    std::snprintf(buf, sizeof buf, "%.6g %c %.6gi", z.real(), z.imag() < 0 ? '-' : '+',
                  std::abs(z.imag()));
  return buf;
}

}  // namespace

std::string format_report(const SynthesisReport& r) {
  std::ostringstream os;
  const auto& t = r.trim;
  const auto& x = t.x;
  os << "== 1. Trim (Ipopt " << t.ipopt_status << ", " << t.ipopt_iterations
     << " iterations; Newton polish " << t.newton_steps << " steps)\n";
  os << "   condition: h = " << fmt("%.1f", r.design.trim.h_ft)
     << " ft, V = " << fmt("%.4f", r.design.trim.V_ft_s)
     << " ft/s, gamma = " << fmt("%.4f", r.design.trim.gamma_rad * model::kRadToDeg) << " deg\n";
  os << "   alpha = " << fmt("%.6f", x(model::kAlpha) * model::kRadToDeg)
     << " deg, theta = " << fmt("%.6f", x(model::kTheta) * model::kRadToDeg)
     << " deg, Phi = " << fmt("%.6f", t.u(model::kPhi))
     << ", delta_e = " << fmt("%.6f", t.u(model::kDeltaE) * model::kRadToDeg) << " deg\n";
  os << "   eta1 = " << fmt("%.6f", x(model::kEta1)) << ", eta2 = " << fmt("%.6f", x(model::kEta2))
     << "\n";
  os << "   residual ||Dx^-1 x_dot|| = " << fmt("%.3e", t.residual_scaled)
     << " (scaled; Ipopt alone " << fmt("%.3e", t.ipopt_residual_scaled) << "; tolerance "
     << fmt("%.1e", r.design.trim.residual_tolerance) << ")\n";
  const auto& tb = r.table1;
  os << "== Table 1 point of the paper (not an equilibrium of this model, method.md §3)\n";
  os << "   V_dot = " << fmt("%+.4f", tb.x_dot(model::kV))
     << " ft/s^2, alpha_dot = " << fmt("%+.3e", tb.x_dot(model::kAlpha))
     << " rad/s, Q_dot = " << fmt("%+.5f", tb.x_dot(model::kQ))
     << " rad/s^2; residual ||Dx^-1 x_dot|| = " << fmt("%.4g", tb.residual_scaled) << "\n";

  const auto& c = r.ctrb;
  os << "== 2. Linearization and controllability (scaled A_bar = Dx^-1 A Dx, B_bar = Dx^-1 B Du)\n";
  os << "   Krylov [B AB ... A^8 B] (normalized) rank " << c.krylov_rank << "/9, singular values:";
  for (Eigen::Index i = 0; i < c.krylov_singular_values.size(); ++i)
    os << " " << fmt("%.3e", c.krylov_singular_values(i));
  os << "\n   PBH sigma_min([lambda I - A, B])/||[A B]|| per eigenvalue (tolerance "
     << fmt("%.0e", c.pbh_tolerance) << "):\n";
  for (const auto& e : c.pbh)
    os << "     lambda = " << complex_str(e.lambda)
       << (e.unstable ? "  [unstable or marginal]" : "") << "  ->  " << fmt("%.3e", e.sigma_min_rel)
       << "\n";
  os << "   controllable: " << (c.controllable ? "yes" : "no")
     << ", stabilizable: " << (c.stabilizable ? "yes" : "no") << " (" << c.num_unstable
     << " unstable or marginal eigenvalue(s))\n";

  const auto& rm = r.ref;
  os << "== 3. Reference model (LQR by SLICOT SB02OD in scaled coordinates, INFO " << rm.lqr.info
     << ", rcond " << fmt("%.3e", rm.lqr.rcond) << ")\n";
  os << "   relative Riccati residual " << fmt("%.3e", rm.lqr.riccati_residual_rel) << "\n";
  os << "   eig(Am) [1/s]:";
  for (Eigen::Index i = 0; i < rm.eig_Am.size(); ++i) os << "  " << complex_str(rm.eig_Am(i));
  os << "\n   ||A - Am - B M||/||A|| = " << fmt("%.3e", rm.matching_A_rel)
     << ", ||Bm - B G||/||Bm|| = " << fmt("%.3e", rm.matching_B_rel)
     << ", ||-C Am^-1 Bm - I|| = " << fmt("%.3e", rm.dc_gain_error) << "\n";

  os << "== 4. Theorem 1 LMI (CSDP, scaled coordinates)\n";
  os << "   certified margin r* = " << fmt("%.6g", r.margin.r_margin) << " (infeasible at "
     << fmt("%.6g", r.margin.r_infeasible) << ", " << r.margin.sdp_solves << " SDP solves)\n";
  os << "   r used = " << fmt("%.6g", r.lmi.r)
     << (r.design.lmi.r_is_fraction ? " (" + fmt("%.3g", r.design.lmi.r_fraction) + " r*)"
                                    : std::string(" (absolute)"))
     << ", CSDP status " << r.lmi.csdp_status << ", t = " << fmt("%.3e", r.lmi.t) << "\n";
  os << "   max eig(X) = " << fmt("%.6e", r.lmi.check.max_eig_X)
     << ", max eig(Schur LMI) = " << fmt("%.6e", r.lmi.check.max_eig_lmi)
     << ", min eig(P_bar) = " << fmt("%.6g", r.lmi.check.min_eig_P)
     << ", mu = 1/epsilon = " << fmt("%.6g", r.lmi.mu) << "\n";

  const auto& g = r.gains;
  os << "== 5. Gains\n";
  os << "   ||S|| (scaled) = " << fmt("%.6g", g.S_norm) << ", q = " << fmt("%.6g", g.q)
     << ", delta = " << fmt("%.6g", g.delta) << "\n";
  if (r.integral) {
    const auto& ir = *r.integral;
    os << "== 6. asmc_integral: augmented error model [x - xm; integrals of V, h errors] (11 "
          "states)\n";
    os << "   augmented LQR: relative Riccati residual " << fmt("%.3e", ir.lqr.riccati_residual_rel)
       << ", ||Abar - Am - Bbar K||/||Abar|| = " << fmt("%.3e", ir.matching_rel)
       << ", max Re eig(Am) = " << fmt("%.6g", ir.max_real_eig_Am) << " 1/s\n";
    os << "   certified margin r* = " << fmt("%.6g", ir.margin.r_margin) << " (infeasible at "
       << fmt("%.6g", ir.margin.r_infeasible) << ", " << ir.margin.sdp_solves
       << " SDP solves); r used = " << fmt("%.6g", ir.gains.r) << ", t = " << fmt("%.3e", ir.lmi.t)
       << "\n";
    os << "   max eig(X) = " << fmt("%.6e", ir.recheck.max_eig_X)
       << ", max eig(Schur LMI) = " << fmt("%.6e", ir.recheck.max_eig_lmi)
       << ", ||S|| (scaled) = " << fmt("%.6g", ir.gains.S_norm)
       << ", q = " << fmt("%.6g", ir.gains.q) << ", delta = " << fmt("%.6g", ir.gains.delta)
       << "\n";
    os << "   sliding poles [1/s]:";
    for (Eigen::Index i = 0; i < ir.eig_sliding.size(); ++i)
      os << "  " << complex_str(ir.eig_sliding(i));
    os << "\n";
  }
  os << "== Timings [s]:";
  for (const auto& [k, v] : r.timings_s) os << " " << k << " " << fmt("%.4f", v) << ";";
  os << " total " << fmt("%.4f", r.total_s) << "\n";
  return os.str();
}

}  // namespace fahv::synthesis
