#include "fahv/sim/arkode_erk_integrator.hpp"

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstdio>
#include <string>

namespace fahv::sim {

struct ArkodeErkIntegrator::Impl {
  model::VehicleParams params;
  model::Disturbance disturbance;
  ErkSettings settings;
  model::Input u = model::Input::Zero();
  std::string failure;  // set by the right-hand side when the model cannot be evaluated

  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  ARKodeButcherTable table = nullptr;
  void* erk = nullptr;
  double t = 0.0;
  model::State x = model::State::Zero();

  // ARKRhsFn: x_dot = f(x, u) + f_dist(t) (Eq. 1, Eq. 3).
  static int rhs(sunrealtype tt, N_Vector yv, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    const Eigen::Map<const model::State> xv(N_VGetArrayPointer(yv));
    try {
      Eigen::Map<model::State>(N_VGetArrayPointer(ydot)) =
          model::state_derivative(self->params, xv, self->u) + self->disturbance.evaluate(tt);
    } catch (const model::ModelDomainError& e) {
      self->failure = e.what();
      return -1;  // unrecoverable
    }
    return 0;
  }

  void check(int flag, const char* call) const {
    if (flag < 0) {
      throw IntegrationError(std::string("ARKODE ERKStep: ") + call + " failed with flag " +
                             std::to_string(flag) + " (" + ERKStepGetReturnFlagName(flag) + ")");
    }
  }

  ~Impl() {
    if (erk) ERKStepFree(&erk);
    if (table) ARKodeButcherTable_Free(table);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

ArkodeErkIntegrator::ArkodeErkIntegrator(const model::VehicleParams& params,
                                         const model::Disturbance& disturbance,
                                         const ErkSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  if (settings.substeps < 1) {
    throw IntegrationError("ArkodeErkIntegrator: substeps = " + std::to_string(settings.substeps) +
                           ": expected at least 1 RK4 step per control period");
  }
  Impl& m = *impl_;
  m.params = params;
  m.disturbance = disturbance;
  m.settings = settings;
  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw IntegrationError("SUNContext_Create failed");
  m.y = N_VNew_Serial(model::kNumStates, m.ctx);
  if (!m.y) throw IntegrationError("ARKODE ERKStep: N_VNew_Serial failed");
  // The classical RK4 tableau (Hairer, Norsett & Wanner, Table 1.2), no embedding.
  sunrealtype c[4] = {0.0, 0.5, 0.5, 1.0};
  sunrealtype A[16] = {0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0,
                       0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  sunrealtype b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  m.table = ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr);
  if (!m.table) throw IntegrationError("ARKODE ERKStep: ARKodeButcherTable_Create failed");
  N_VConst(0.0, m.y);
  m.erk = ERKStepCreate(&Impl::rhs, 0.0, m.y, m.ctx);
  if (!m.erk) throw IntegrationError("ARKODE ERKStep: ERKStepCreate failed");
  m.check(ERKStepSetUserData(m.erk, &m), "ERKStepSetUserData");
  m.check(ERKStepSetTable(m.erk, m.table), "ERKStepSetTable");
}

ArkodeErkIntegrator::~ArkodeErkIntegrator() = default;

void ArkodeErkIntegrator::reset(double t0, const model::State& x0) {
  Impl& m = *impl_;
  Eigen::Map<model::State>(N_VGetArrayPointer(m.y)) = x0;
  m.check(ERKStepReset(m.erk, t0, m.y), "ERKStepReset");
  m.t = t0;
  m.x = x0;
}

const model::State& ArkodeErkIntegrator::advance(const model::Input& u, double t1) {
  Impl& m = *impl_;
  if (!(t1 > m.t)) {
    throw IntegrationError("ArkodeErkIntegrator::advance: t1 = " + std::to_string(t1) +
                           " is not after the current time " + std::to_string(m.t));
  }
  model::check_domain(m.x, u);  // ModelDomainError, as the other integrators
  m.u = u;
  m.failure.clear();
  // One ERKStepEvolve per sub-step, each from an ERKStepReset: ARKODE otherwise
  // reuses f at the end of a step (kept for its dense output) as the first
  // stage of the next, which is stale across the input jump at a period
  // boundary and, measured, not the method's own stage within a period either
  // (1e-8 apart in the elastic rates). Sub-step times from the period start.
  const int n = m.settings.substeps;
  const double t0 = m.t;
  const double h = (t1 - t0) / n;
  for (int i = 0; i < n; ++i) {
    const double ta = t0 + i * h;
    const double tb = (i + 1 == n) ? t1 : t0 + (i + 1) * h;
    m.check(ERKStepReset(m.erk, ta, m.y), "ERKStepReset");
    m.check(ERKStepSetFixedStep(m.erk, tb - ta), "ERKStepSetFixedStep");
    m.check(ERKStepSetStopTime(m.erk, tb), "ERKStepSetStopTime");  // ends exactly on tb
    sunrealtype tret = ta;
    const int flag = ERKStepEvolve(m.erk, tb, m.y, &tret, ARK_NORMAL);
    if (flag < 0) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "integration from t = %.6f s to %.6f s failed: ", t0, t1);
      throw IntegrationError(buf + (m.failure.empty() ? std::string("ARKODE ERKStep flag ") +
                                                            ERKStepGetReturnFlagName(flag)
                                                      : m.failure));
    }
  }
  m.x = Eigen::Map<const model::State>(N_VGetArrayPointer(m.y));
  m.t = t1;
  return m.x;
}

double ArkodeErkIntegrator::time() const {
  return impl_->t;
}

const model::State& ArkodeErkIntegrator::state() const {
  return impl_->x;
}

IntegratorStats ArkodeErkIntegrator::stats() const {
  // ERKStepReset keeps the counters: they are cumulative, as the interface wants.
  long steps = 0, nfe = 0;
  ERKStepGetNumSteps(impl_->erk, &steps);
  ERKStepGetNumRhsEvals(impl_->erk, &nfe);
  IntegratorStats s;
  s.steps = steps;
  s.rhs_evals = nfe;
  return s;
}

}  // namespace fahv::sim
