#include "fahv/synthesis/trim.hpp"

#include <Eigen/LU>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <sstream>
#include <stdexcept>

#include "fahv/model/vehicle_model.hpp"

namespace fahv::synthesis {
namespace {

using model::kAlpha;
using model::kDeltaE;
using model::kEta1;
using model::kEta1Dot;
using model::kEta2;
using model::kEta2Dot;
using model::kPhi;
using model::kQ;
using model::kTheta;
using model::kV;

constexpr int kNz = 5;  // unknowns z = [alpha, Phi, delta_e, eta1, eta2]
constexpr int kNg = 5;  // equations [V_dot, alpha_dot, Q_dot, eta1_dd, eta2_dd]
// Rows of x_dot that are trim equations, in equation order.
constexpr int kEqRows[kNg] = {kV, kAlpha, kQ, kEta1Dot, kEta2Dot};

using Vec5 = Eigen::Matrix<double, kNz, 1>;
using Mat5 = Eigen::Matrix<double, kNg, kNz>;

// The trim problem in scaled unknowns z_bar = z ./ z_scale and scaled
// equations g = x_dot(rows) ./ Dx(rows).
struct TrimProblem {
  const model::VehicleParams& p;
  const TrimDesign& d;
  model::State Dx;
  Vec5 z_scale;

  void point(const Vec5& zbar, model::State& x, model::Input& u) const {
    const Vec5 z = zbar.cwiseProduct(z_scale);
    x.setZero();
    x(model::kH) = d.h_ft;
    x(kV) = d.V_ft_s;
    x(kAlpha) = z(0);
    x(kTheta) = z(0) + d.gamma_rad;  // theta = alpha + gamma
    x(kEta1) = z(3);
    x(kEta2) = z(4);
    u(kPhi) = z(1);
    u(kDeltaE) = z(2);
  }
  Vec5 g(const Vec5& zbar) const {
    model::State x;
    model::Input u;
    point(zbar, x, u);
    const model::State xd = model::state_derivative(p, x, u);
    Vec5 out;
    for (int i = 0; i < kNg; ++i) out(i) = xd(kEqRows[i]) / Dx(kEqRows[i]);
    return out;
  }
  Mat5 jacobian(const Vec5& zbar) const {
    model::State x;
    model::Input u;
    point(zbar, x, u);
    const model::Linearization lin = model::linearize(p, x, u);
    Mat5 J;
    for (int i = 0; i < kNg; ++i) {
      const int r = kEqRows[i];
      // d/d alpha includes theta = alpha + gamma.
      J(i, 0) = lin.A(r, kAlpha) + lin.A(r, kTheta);
      J(i, 1) = lin.B(r, kPhi);
      J(i, 2) = lin.B(r, kDeltaE);
      J(i, 3) = lin.A(r, kEta1);
      J(i, 4) = lin.A(r, kEta2);
      J.row(i) /= Dx(r);
    }
    return J * z_scale.asDiagonal();
  }
};

// Ipopt adapter: min 1/2 ||z_bar - z_bar_guess||^2 s.t. g(z_bar) = 0, bounds.
// The objective only selects, among isolated roots, the one nearest the guess.
class TrimNlp : public Ipopt::TNLP {
 public:
  TrimNlp(const TrimProblem& prob, const Vec5& guess, const Vec5& lo, const Vec5& hi)
      : prob_(prob), guess_(guess), lo_(lo), hi_(hi), solution_(guess) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = kNz;
    m = kNg;
    nnz_jac = kNz * kNg;
    nnz_h = 0;  // limited-memory Hessian
    style = TNLP::C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    for (int i = 0; i < kNz; ++i) {
      xl[i] = lo_(i);
      xu[i] = hi_(i);
    }
    for (int i = 0; i < kNg; ++i) gl[i] = gu[i] = 0.0;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x)
      for (int i = 0; i < kNz; ++i) x[i] = guess_(i);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.5 * (Eigen::Map<const Vec5>(x) - guess_).squaredNorm();
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    Eigen::Map<Vec5> gm(grad);
    gm = Eigen::Map<const Vec5>(x) - guess_;
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    try {
      Eigen::Map<Vec5> gm(g);
      gm = prob_.g(Eigen::Map<const Vec5>(x));
    } catch (const std::exception&) {
      return false;  // outside the model's domain: Ipopt backtracks
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (int i = 0; i < kNg; ++i)
        for (int j = 0; j < kNz; ++j) {
          iRow[i * kNz + j] = i;
          jCol[i * kNz + j] = j;
        }
      return true;
    }
    try {
      const Mat5 J = prob_.jacobian(Eigen::Map<const Vec5>(x));
      for (int i = 0; i < kNg; ++i)
        for (int j = 0; j < kNz; ++j) values[i * kNz + j] = J(i, j);
    } catch (const std::exception&) {
      return false;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution_ = Eigen::Map<const Vec5>(x);
  }
  const Vec5& solution() const { return solution_; }

 private:
  const TrimProblem& prob_;
  Vec5 guess_, lo_, hi_, solution_;
};

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Status_" + std::to_string(static_cast<int>(s));
}

}  // namespace

double trim_residual_scaled(const model::State& x_dot, const model::State& x,
                            const model::State& state_scale) {
  model::State r = x_dot;
  r(model::kH) -= x(kV) * std::sin(x(kTheta) - x(kAlpha));  // commanded climb rate
  return r.cwiseQuotient(state_scale).norm();
}

TrimResult solve_trim(const model::VehicleParams& p, const TrimDesign& d, const model::State& Dx) {
  TrimProblem prob{p, d, Dx, Vec5::Zero()};
  // Unknown scales: alpha, Phi, delta_e, eta1, eta2.
  prob.z_scale << Dx(kAlpha), 0.1, 0.1, Dx(kEta1), Dx(kEta2);

  // Initial guess: eta at the static deflection of the guessed alpha, delta_e.
  Vec5 z0;
  {
    model::State x = model::State::Zero();
    x(model::kH) = d.h_ft;
    x(kV) = d.V_ft_s;
    x(kAlpha) = d.alpha0_rad;
    const model::Forces f = model::forces(p, x, model::Input(d.Phi0, d.delta_e0_rad));
    z0 << d.alpha0_rad, d.Phi0, d.delta_e0_rad, f.N1 / (p.omega1 * p.omega1),
        f.N2 / (p.omega2 * p.omega2);
  }
  Vec5 lo, hi;
  lo << d.alpha_min_rad, d.Phi_min, d.delta_e_min_rad, -1e19, -1e19;
  hi << d.alpha_max_rad, d.Phi_max, d.delta_e_max_rad, 1e19, 1e19;
  const Vec5 zbar0 = z0.cwiseQuotient(prob.z_scale);
  Vec5 lo_bar = lo.cwiseQuotient(prob.z_scale), hi_bar = hi.cwiseQuotient(prob.z_scale);
  for (int i = 3; i < kNz; ++i) {
    lo_bar(i) = -1e19;
    hi_bar(i) = 1e19;
  }

  Ipopt::SmartPtr<TrimNlp> nlp = new TrimNlp(prob, zbar0, lo_bar, hi_bar);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  app->Options()->SetIntegerValue("max_iter", 500);
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("trim: Ipopt failed to initialize");
  const Ipopt::ApplicationReturnStatus status =
      app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));

  TrimResult res;
  res.ipopt_status = status_name(status);
  res.ipopt_iterations = IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : -1;
  if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) {
    std::ostringstream os;
    os << "trim: Ipopt did not converge (" << res.ipopt_status << ") at h = " << d.h_ft
       << " ft, V = " << d.V_ft_s << " ft/s, gamma = " << d.gamma_rad * model::kRadToDeg
       << " deg; |g| = " << prob.g(nlp->solution()).norm();
    throw std::runtime_error(os.str());
  }
  Vec5 zbar = nlp->solution();
  res.ipopt_residual_scaled = prob.g(zbar).norm();

  // Newton polish on the square system g(z_bar) = 0 (exact Jacobian).
  for (int k = 0; k < 8; ++k) {
    const Vec5 g = prob.g(zbar);
    if (g.norm() < 1e-14) break;
    const Eigen::FullPivLU<Mat5> lu(prob.jacobian(zbar));
    if (!lu.isInvertible()) break;
    const Vec5 step = lu.solve(-g);
    const Vec5 trial = zbar + step;
    if (prob.g(trial).norm() >= g.norm()) break;
    zbar = trial;
    ++res.newton_steps;
  }

  prob.point(zbar, res.x, res.u);
  res.x_dot = model::state_derivative(p, res.x, res.u);
  res.residual_scaled = trim_residual_scaled(res.x_dot, res.x, Dx);
  if (!(res.residual_scaled < d.residual_tolerance)) {
    std::ostringstream os;
    os.precision(3);
    os << "trim: residual ||Dx^-1 x_dot|| = " << res.residual_scaled
       << " (scaled) is not below the tolerance " << d.residual_tolerance << " at "
       << model::describe_point(res.x, res.u);
    throw std::runtime_error(os.str());
  }
  for (int i = 0; i < 3; ++i) {
    const double v = zbar(i) * prob.z_scale(i);
    if (v < lo(i) - 1e-12 || v > hi(i) + 1e-12)
      throw std::runtime_error("trim: Newton polish left the configured bounds at " +
                               model::describe_point(res.x, res.u));
  }
  return res;
}

Table1Point table1_residual(const model::VehicleParams& p, const model::State& Dx) {
  // Paper, Table 1 (Hu et al. 2012).
  constexpr double kH = 85000.0, kVel = 7702.0808, kAlphaDeg = 1.5153, kPhi0 = 0.2514,
                   kDeltaEDeg = 11.4635;
  Table1Point t;
  t.x(model::kH) = kH;
  t.x(kV) = kVel;
  t.x(kAlpha) = kAlphaDeg * model::kDegToRad;
  t.x(kTheta) = t.x(kAlpha);
  t.u << kPhi0, kDeltaEDeg * model::kDegToRad;
  const model::Forces f = model::forces(p, t.x, t.u);
  t.x(kEta1) = f.N1 / (p.omega1 * p.omega1);  // static deflection eta_i = N_i / omega_i^2
  t.x(kEta2) = f.N2 / (p.omega2 * p.omega2);
  t.x_dot = model::state_derivative(p, t.x, t.u);
  t.residual_scaled = t.x_dot.cwiseQuotient(Dx).norm();
  return t;
}

}  // namespace fahv::synthesis
