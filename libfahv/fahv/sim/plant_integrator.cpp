#include "fahv/sim/plant_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdio>

#include "fahv/sim/eigen_dense_solver.hpp"

namespace fahv::sim {

using model::kNumStates;

struct PlantIntegrator::Impl {
  model::VehicleParams params;
  model::Disturbance disturbance;
  CvodeSettings settings;
  model::Input u = model::Input::Zero();
  std::string failure;  // set by a callback that could not evaluate the model

  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  void* cvode = nullptr;
  bool initialized = false;
  IntegratorStats total;  // CVodeReInit resets CVODE's counters: accumulate here

  static Eigen::Map<const model::State> view(N_Vector v) {
    return Eigen::Map<const model::State>(N_VGetArrayPointer(v));
  }

  // CVRhsFn: x_dot = f(x, u) + f_dist(t).
  static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    const model::State x = view(yv);
    try {
      const model::State f =
          model::state_derivative(self->params, x, self->u) + self->disturbance.evaluate(t);
      Eigen::Map<model::State>(N_VGetArrayPointer(ydot)) = f;
    } catch (const model::ModelDomainError& e) {
      self->failure = e.what();
      return -1;  // unrecoverable
    }
    return 0;
  }

  // CVLsJacFn: the exact df/dx (the disturbance does not depend on x).
  static int jac(sunrealtype /*t*/, N_Vector yv, N_Vector /*fy*/, SUNMatrix Jm, void* user,
                 N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    const model::State x = view(yv);
    try {
      const model::Linearization lin = model::linearize(self->params, x, self->u);
      // SUNDIALS dense matrices are column-major, like Eigen's default.
      Eigen::Map<model::StateMatrix>(SUNDenseMatrix_Data(Jm)) = lin.A;
    } catch (const model::ModelDomainError& e) {
      self->failure = e.what();
      return -1;
    }
    return 0;
  }

  void check(int flag, const char* call) const {
    if (flag < 0) {
      throw IntegrationError(std::string("CVODE: ") + call + " failed with flag " +
                             std::to_string(flag) + " (" + CVodeGetReturnFlagName(flag) + ")");
    }
  }

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (atol) N_VDestroy(atol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

PlantIntegrator::PlantIntegrator(const model::VehicleParams& params,
                                 const model::Disturbance& disturbance,
                                 const CvodeSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  auto& s = *impl_;
  s.params = params;
  s.disturbance = disturbance;
  s.settings = settings;
  if (SUNContext_Create(nullptr, &s.ctx) != 0) throw IntegrationError("SUNContext_Create failed");
  s.y = N_VNew_Serial(kNumStates, s.ctx);
  s.atol = N_VNew_Serial(kNumStates, s.ctx);
  s.J = SUNDenseMatrix(kNumStates, kNumStates, s.ctx);
  s.LS = make_eigen_dense_solver(s.ctx);  // same LU method as SUNLinSol_Dense, fixed-size
  s.cvode = CVodeCreate(CV_BDF, s.ctx);
  if (!s.y || !s.atol || !s.J || !s.LS || !s.cvode) {
    throw IntegrationError("CVODE: could not allocate the solver");
  }
  Eigen::Map<model::State>(N_VGetArrayPointer(s.atol)) = settings.atol;
  N_VConst(0.0, s.y);
}

PlantIntegrator::~PlantIntegrator() = default;

void PlantIntegrator::reset(double t0, const model::State& x0) {
  t_ = t0;
  x_ = x0;
}

const model::State& PlantIntegrator::advance(const model::Input& u, double t1) {
  auto& s = *impl_;
  if (!(t1 > t_)) {
    throw IntegrationError("PlantIntegrator::advance: t1 = " + std::to_string(t1) +
                           " is not after the current time " + std::to_string(t_));
  }
  model::check_domain(x_, u);
  s.u = u;
  s.failure.clear();
  Eigen::Map<model::State>(N_VGetArrayPointer(s.y)) = x_;
  if (!s.initialized) {
    s.check(CVodeInit(s.cvode, &Impl::rhs, t_, s.y), "CVodeInit");
    s.check(CVodeSVtolerances(s.cvode, s.settings.rtol, s.atol), "CVodeSVtolerances");
    s.check(CVodeSetUserData(s.cvode, &s), "CVodeSetUserData");
    s.check(CVodeSetLinearSolver(s.cvode, s.LS, s.J), "CVodeSetLinearSolver");
    s.check(CVodeSetJacFn(s.cvode, &Impl::jac), "CVodeSetJacFn");
    s.check(CVodeSetMaxNumSteps(s.cvode, s.settings.max_steps), "CVodeSetMaxNumSteps");
    if (s.settings.max_step_s > 0.0) {
      s.check(CVodeSetMaxStep(s.cvode, s.settings.max_step_s), "CVodeSetMaxStep");
    }
    s.initialized = true;
  } else {
    // u is discontinuous at every period boundary: restart the multistep method.
    s.check(CVodeReInit(s.cvode, t_, s.y), "CVodeReInit");
  }
  s.check(CVodeSetStopTime(s.cvode, t1), "CVodeSetStopTime");
  sunrealtype t_reached = t_;
  const int flag = CVode(s.cvode, t1, s.y, &t_reached, CV_NORMAL);
  if (flag < 0) {
    std::string why = !s.failure.empty()
                          ? s.failure
                          : std::string("CVODE returned ") + CVodeGetReturnFlagName(flag);
    char buf[96];
    std::snprintf(buf, sizeof buf, "integration from t = %.6f s to %.6f s failed: ", t_, t1);
    throw IntegrationError(buf + why);
  }
  long v = 0;
  CVodeGetNumSteps(s.cvode, &v);
  s.total.steps += v;
  CVodeGetNumRhsEvals(s.cvode, &v);
  s.total.rhs_evals += v;
  CVodeGetNumJacEvals(s.cvode, &v);
  s.total.jac_evals += v;
  x_ = Impl::view(s.y);
  t_ = t1;
  return x_;
}

IntegratorStats PlantIntegrator::stats() const {
  return impl_->total;
}

}  // namespace fahv::sim
