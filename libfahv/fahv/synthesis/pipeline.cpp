#include "fahv/synthesis/pipeline.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>
#include <type_traits>

#include "fahv/gains/file_hash.hpp"
#include "fahv/gains/gains_check.hpp"
#include "fahv/gains/provenance.hpp"

namespace fahv::synthesis {
namespace {

using Clock = std::chrono::steady_clock;

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Trim condition after the command-line overrides.
TrimDesign effective_trim(TrimDesign t, const SynthesisOptions& o) {
  if (o.h_ft) t.h_ft = *o.h_ft;
  if (o.V_ft_s) t.V_ft_s = *o.V_ft_s;
  if (o.gamma_deg) t.gamma_rad = *o.gamma_deg * model::kDegToRad;
  return t;
}

void record_trim_condition(std::map<std::string, std::string>& inputs, const TrimDesign& t) {
  inputs["trim_h_ft"] = g17(t.h_ft);
  inputs["trim_V_ft_s"] = g17(t.V_ft_s);
  inputs["trim_gamma_rad"] = g17(t.gamma_rad);
}

// Where the gains came from: input files and their hashes, trim condition,
// each solver's status (what check_fresh compares later).
void record_provenance(const SynthesisOptions& o, SynthesisReport& rep) {
  gains::Gains& g = rep.gains;
  g.created_utc = utc_now();
  g.inputs["vehicle_file"] = o.vehicle_file.string();
  g.inputs["vehicle_sha256"] = gains::input_sha256(o.vehicle_file, o.vehicle_overrides);
  g.inputs["design_file"] = o.design_file.string();
  g.inputs["design_sha256"] = gains::input_sha256(o.design_file, o.design_overrides);
  g.inputs["vehicle_file_absolute"] = std::filesystem::weakly_canonical(o.vehicle_file).string();
  g.inputs["design_file_absolute"] = std::filesystem::weakly_canonical(o.design_file).string();
  record_trim_condition(g.inputs, rep.design.trim);
  g.statuses["trim"] = rep.trim.ipopt_status;
  g.statuses["lqr"] = "SB02OD INFO=" + std::to_string(rep.ref.lqr.info);
  g.statuses["lmi"] = "CSDP status " + std::to_string(rep.lmi.csdp_status);
  g.statuses["lmi_margin"] =
      "bisection converged in " + std::to_string(rep.margin.sdp_solves) + " SDP solves";
}

// What compute_gains finds on the way that the checks report.
struct SurfaceChecks {
  double sb_rcond = 0.0;    // of S B
  double p_min_phys = 0.0;  // min eig of the physical P
};

// The controller's matrices in physical units: P from the LMI, the sliding
// surface S (Eq. 9) and the products the control law (Eq. 24-25) uses.
// Throws when S B is singular or P is not positive definite.
SurfaceChecks compute_gains(SynthesisReport& rep, double r) {
  const DesignConfig& d = rep.design;
  const model::State& Dx = d.state_scale;
  gains::Gains& g = rep.gains;
  g.x_trim = rep.trim.x;
  g.u_trim = rep.trim.u;
  g.state_scale = Dx;
  g.input_scale = d.input_scale;
  g.A = rep.sys.A;
  g.B = rep.sys.B;
  g.C = rep.sys.C;
  g.M = rep.ref.M;
  g.G = rep.ref.G;
  g.Am = rep.ref.Am;
  g.Bm = rep.ref.Bm;
  const model::StateMatrix Dxm = Dx.asDiagonal();
  const model::StateMatrix Dx_inv = Dx.cwiseInverse().asDiagonal();
  g.P = Dxm * rep.lmi.P_bar * Dxm;  // P = Dx P_bar Dx
  g.P = 0.5 * (g.P + g.P.transpose());
  g.mu = rep.lmi.mu;
  g.r = r;
  // The largest r found feasible: the bisection's, or an absolute lmi.r found
  // feasible above it. r <= r_margin is a relation every reader checks.
  g.r_margin = std::max(rep.margin.r_margin, r);
  const model::StateMatrix P_bar_inv = rep.lmi.P_bar.inverse();
  const model::StateMatrix P_inv = Dx_inv * P_bar_inv * Dx_inv;
  g.S = rep.sys.B.transpose() * P_inv;  // S = B^T P^-1 (Eq. 9)
  const gains::InputSquare SB = g.S * rep.sys.B;
  const Eigen::FullPivLU<gains::InputSquare> sb_lu(SB);
  if (!sb_lu.isInvertible() || sb_lu.rcond() < 1e-12)
    throw std::runtime_error("S B is singular (rcond " + g17(sb_lu.rcond()) + ")");
  g.SB_inv = sb_lu.inverse();
  g.SB_inv_S_Am = g.SB_inv * g.S * g.Am;  // (SB)^-1 S Am (Eq. 24)
  g.S_norm = Eigen::JacobiSVD<Eigen::MatrixXd>(g.S * Dxm).singularValues()(0);
  g.q = d.q;
  g.delta = d.delta;
  const double p_min_phys =
      Eigen::SelfAdjointEigenSolver<model::StateMatrix>(g.P).eigenvalues().minCoeff();
  if (!(p_min_phys > 0.0)) throw std::runtime_error("P (physical) is not positive definite");
  return {sb_lu.rcond(), p_min_phys};
}

// Every stage's a-posteriori figures, written into the gains file's checks.
void record_checks(SynthesisReport& rep, const SurfaceChecks& surface) {
  auto& c = rep.gains.checks;
  c["trim_residual_scaled"] = rep.trim.residual_scaled;
  c["trim_ipopt_residual_scaled"] = rep.trim.ipopt_residual_scaled;
  c["trim_newton_steps"] = rep.trim.newton_steps;
  c["table1_residual_scaled"] = rep.table1.residual_scaled;
  c["table1_V_dot_ft_s2"] = rep.table1.x_dot(model::kV);
  c["table1_Q_dot_rad_s2"] = rep.table1.x_dot(model::kQ);
  c["ctrb_krylov_rank"] = rep.ctrb.krylov_rank;
  c["ctrb_krylov_sigma_min_over_max"] =
      rep.ctrb.krylov_singular_values.minCoeff() / rep.ctrb.krylov_singular_values.maxCoeff();
  c["ctrb_pbh_min_all"] = rep.ctrb.pbh_min_all;
  if (std::isfinite(rep.ctrb.pbh_min_unstable))
    c["ctrb_pbh_min_unstable"] = rep.ctrb.pbh_min_unstable;
  c["ctrb_num_unstable"] = rep.ctrb.num_unstable;
  c["lqr_riccati_residual_rel"] = rep.ref.lqr.riccati_residual_rel;
  c["lqr_rcond"] = rep.ref.lqr.rcond;
  c["Am_max_real_eig"] = rep.ref.max_real_eig_Am;
  c["matching_A_rel"] = rep.ref.matching_A_rel;
  c["matching_B_rel"] = rep.ref.matching_B_rel;
  c["dc_gain_error"] = rep.ref.dc_gain_error;
  c["lmi_t"] = rep.lmi.t;
  c["lmi_max_eig_X"] = rep.lmi.check.max_eig_X;
  c["lmi_max_eig_schur"] = rep.lmi.check.max_eig_lmi;
  c["lmi_min_eig_P_bar"] = rep.lmi.check.min_eig_P;
  c["lmi_min_eig_P_physical"] = surface.p_min_phys;
  c["lmi_r_infeasible"] = rep.margin.r_infeasible;
  c["lmi_margin_max_eig_X"] = rep.margin.at_margin.check.max_eig_X;
  c["SB_rcond"] = surface.sb_rcond;
}

template <typename F>
auto stage(SynthesisReport& rep, const std::string& name, F&& f) {
  const auto t0 = Clock::now();
  try {
    if constexpr (std::is_void_v<decltype(f())>) {
      f();
      rep.timings_s[name] = std::chrono::duration<double>(Clock::now() - t0).count();
    } else {
      auto r = f();
      rep.timings_s[name] = std::chrono::duration<double>(Clock::now() - t0).count();
      return r;
    }
  } catch (const SynthesisError&) {
    throw;
  } catch (const config::ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw SynthesisError(name, e.what());
  }
}

}  // namespace

SynthesisReport run_synthesis(const SynthesisOptions& o) {
  const auto t_start = Clock::now();
  SynthesisReport rep;
  const model::VehicleParams p = model::load_vehicle_params(o.vehicle_file, o.vehicle_overrides);
  rep.design = load_design_config(o.design_file, o.design_overrides);
  rep.design.trim = effective_trim(rep.design.trim, o);
  const DesignConfig& d = rep.design;
  const model::State& Dx = d.state_scale;
  const model::Input& Du = d.input_scale;
  if (!(d.trim.V_ft_s > 0.0) || !std::isfinite(d.trim.h_ft) || !std::isfinite(d.trim.gamma_rad))
    throw SynthesisError("trim", "the trim condition must have finite h, gamma and V > 0");

  // 1. Trim (method.md §3) and the Table 1 residual.
  rep.trim = stage(rep, "trim", [&] { return solve_trim(p, d.trim, Dx); });
  rep.table1 = table1_residual(p, Dx);

  // 2. Linearization (Eq. 2) and controllability on scaled matrices.
  stage(rep, "linearization", [&] {
    rep.sys = linearize_at_trim(p, rep.trim.x, rep.trim.u, Dx, Du);
    rep.ctrb = check_controllability(rep.sys.A_bar, rep.sys.B_bar);
    if (!rep.ctrb.stabilizable) {
      std::ostringstream os;
      os << "(A, B) is not stabilizable: PBH min sigma over unstable eigenvalues = "
         << rep.ctrb.pbh_min_unstable << " (tolerance " << rep.ctrb.pbh_tolerance << ")";
      throw std::runtime_error(os.str());
    }
  });

  // 3. Reference model (Eq. 4, Assumption 3).
  rep.ref = stage(rep, "reference_model", [&] {
    return design_reference_model(rep.sys, Dx, Du, d.lqr_state_weight, d.lqr_input_weight);
  });

  // 4. Theorem 1 LMI in scaled coordinates: margin, then the r used.
  const model::StateMatrix Am_bar = Dx.cwiseInverse().asDiagonal() * rep.ref.Am * Dx.asDiagonal();
  const model::InputMatrix B_sur = Dx.cwiseInverse().asDiagonal() * rep.sys.B;  // Dx^-1 B
  rep.margin = stage(rep, "lmi_margin", [&] {
    return find_margin(Am_bar, B_sur, d.lmi.bisection_initial_r, d.lmi.bisection_relative_tolerance,
                       d.lmi.feasibility_tolerance);
  });
  const double r = d.lmi.r_is_fraction ? d.lmi.r_fraction * rep.margin.r_margin : d.lmi.r_value;
  rep.lmi = stage(rep, "lmi", [&] {
    LmiSolution s = solve_lmi(Am_bar, B_sur, r, d.lmi.feasibility_tolerance);
    if (!s.feasible) {
      std::ostringstream os;
      os << "the Theorem 1 LMI is infeasible at r = " << r
         << " (certified margin r* = " << rep.margin.r_margin << "); CSDP status " << s.csdp_status
         << ", t = " << s.t << " (needs > " << s.t_tolerance << ")"
         << (s.check.passed ? "" : "; verification: " + s.check.diagnostic)
         << ". No gains file written.";
      throw std::runtime_error(os.str());
    }
    return s;
  });

  // 5. Gains (Eq. 9, 24-25), physical units.
  stage(rep, "gains", [&] {
    record_provenance(o, rep);
    const SurfaceChecks surface = compute_gains(rep, r);
    record_checks(rep, surface);
  });

  // 6. The integral-augmented design of asmc_integral (if the design has it).
  if (d.integral) {
    rep.integral = stage(rep, "asmc_integral", [&] {
      IntegralDesignResult ir = design_integral(rep.sys, rep.ref, d);
      rep.gains.integral = ir.gains;
      record_integral_checks(ir, rep.gains.checks);
      rep.gains.statuses["integral_lqr"] = "SB02OD INFO=" + std::to_string(ir.lqr.info);
      rep.gains.statuses["integral_lmi"] = "CSDP status " + std::to_string(ir.lmi.csdp_status);
      rep.gains.statuses["integral_lmi_margin"] =
          "bisection converged in " + std::to_string(ir.margin.sdp_solves) + " SDP solves";
      return ir;
    });
  }
  rep.total_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return rep;
}

SynthesisReport synthesize_to_file(const SynthesisOptions& options,
                                   const std::filesystem::path& out) {
  try {
    SynthesisReport rep = run_synthesis(options);
    // What every reader will check: a file they would refuse is never written.
    gains::check_relations(rep.gains, out.string());
    gains::write_gains(rep.gains, out);
    return rep;
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(out, ec);  // never leave a stale file that looks new
    throw;
  }
}

gains::Freshness check_fresh(const std::filesystem::path& gains_file, const SynthesisOptions& o) {
  if (!std::filesystem::exists(gains_file)) return {false, gains_file.string() + " does not exist"};
  try {
    std::map<std::string, std::string> now{
        {"vehicle_sha256", gains::input_sha256(o.vehicle_file, o.vehicle_overrides)},
        {"design_sha256", gains::input_sha256(o.design_file, o.design_overrides)}};
    record_trim_condition(
        now, effective_trim(load_design_config(o.design_file, o.design_overrides).trim, o));
    return gains::compare_inputs(gains::read_gains(gains_file), gains_file, now);
  } catch (const std::exception& e) {
    return {false, gains_file.string() + " is not fresh: " + e.what()};
  }
}

}  // namespace fahv::synthesis
