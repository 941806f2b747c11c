#include "fahv/sim/eigen_dense_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <memory>
#include <new>

#include "fahv/model/state.hpp"

namespace fahv::sim {
namespace {

using Matrix = Eigen::Matrix<double, model::kNumStates, model::kNumStates>;
using Vector = Eigen::Matrix<double, model::kNumStates, 1>;

struct Content {
  Eigen::PartialPivLU<Matrix> lu;
  sunindextype last_flag = 0;
};

Content& content(SUNLinearSolver s) {
  return *static_cast<Content*>(s->content);
}

SUNLinearSolver_Type get_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}
SUNLinearSolver_ID get_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}

int setup(SUNLinearSolver s, SUNMatrix A) {
  Content& c = content(s);
  if (SUNDenseMatrix_Rows(A) != model::kNumStates ||
      SUNDenseMatrix_Columns(A) != model::kNumStates) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  c.lu.compute(
      Eigen::Map<const Matrix>(SUNDenseMatrix_Data(A)));  // column-major, as Eigen's default
  // A zero pivot: singular (SUNLinSol_Dense reports the 1-based column).
  const auto diag = c.lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < diag.size(); ++i) {
    if (diag(i) == 0.0) {
      c.last_flag = static_cast<sunindextype>(i + 1);
      return SUNLS_LUFACT_FAIL;
    }
  }
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = content(s);
  Eigen::Map<Vector>(N_VGetArrayPointer(x)) =
      c.lu.solve(Eigen::Map<const Vector>(N_VGetArrayPointer(b)));
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver s) {
  return content(s).last_flag;
}

int free_solver(SUNLinearSolver s) {
  if (s == nullptr) return SUNLS_SUCCESS;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_eigen_dense_solver(SUNContext ctx) {
  auto c = std::make_unique<Content>();
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (s == nullptr) throw std::bad_alloc();
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = free_solver;
  s->content = c.release();
  return s;
}

}  // namespace fahv::sim
