// The CVODE linear solver: through the SUNLinearSolver interface, against an
// independent solve (Eigen's full-pivoting LU) and SUNDIALS' own dense solver.
#include "fahv/sim/eigen_dense_solver.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>

namespace fahv::sim {
namespace {

constexpr int n = 9;
using Matrix = Eigen::Matrix<double, n, n>;
using Vector = Eigen::Matrix<double, n, 1>;

struct Fixture {
  SUNContext ctx = nullptr;
  SUNMatrix A = nullptr;
  N_Vector x = nullptr, b = nullptr;
  Fixture() {
    SUNContext_Create(nullptr, &ctx);
    A = SUNDenseMatrix(n, n, ctx);
    x = N_VNew_Serial(n, ctx);
    b = N_VNew_Serial(n, ctx);
  }
  ~Fixture() {
    N_VDestroy(b);
    N_VDestroy(x);
    SUNMatDestroy(A);
    SUNContext_Free(&ctx);
  }
  void set(const Matrix& m, const Vector& rhs) {
    Eigen::Map<Matrix>(SUNDenseMatrix_Data(A)) = m;
    Eigen::Map<Vector>(N_VGetArrayPointer(b)) = rhs;
  }
  Vector solution() const { return Eigen::Map<const Vector>(N_VGetArrayPointer(x)); }
};

// I - gamma J with a J of the model's scale mix (entries from 1e-7 to 1e3).
Matrix newton_matrix(int seed) {
  std::srand(static_cast<unsigned>(seed));
  Matrix J = Matrix::Random();
  for (int j = 0; j < n; ++j) J.col(j) *= std::pow(10.0, (j % 5) - 2);
  J(5, 1) = 4e-7;
  return Matrix::Identity() - 1e-3 * J;
}

TEST(EigenDenseSolver, SolvesNewtonSystemsLikeAnIndependentSolver) {
  Fixture f;
  SUNLinearSolver ls = make_eigen_dense_solver(f.ctx);
  SUNLinearSolver reference = SUNLinSol_Dense(f.x, f.A, f.ctx);
  EXPECT_EQ(SUNLinSolGetType(ls), SUNLINEARSOLVER_DIRECT);
  for (int seed = 1; seed <= 20; ++seed) {
    const Matrix M = newton_matrix(seed);
    const Vector rhs = Vector::Random();
    const Vector expected = M.fullPivLu().solve(rhs);
    f.set(M, rhs);
    ASSERT_EQ(SUNLinSolSetup(ls, f.A), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(ls, f.A, f.x, f.b, 0.0), SUNLS_SUCCESS);
    const Vector ours = f.solution();
    EXPECT_LE((ours - expected).norm(), 1e-12 * expected.norm()) << "seed " << seed;
    EXPECT_LE((M * ours - rhs).norm(), 1e-12 * rhs.norm()) << "seed " << seed;
    // SUNDIALS' own dense LU factors in place: give it a fresh copy.
    f.set(M, rhs);
    ASSERT_EQ(SUNLinSolSetup(reference, f.A), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(reference, f.A, f.x, f.b, 0.0), SUNLS_SUCCESS);
    EXPECT_LE((ours - f.solution()).norm(), 1e-12 * expected.norm()) << "seed " << seed;
  }
  SUNLinSolFree(reference);
  SUNLinSolFree(ls);
}

TEST(EigenDenseSolver, ASingularMatrixIsARecoverableSetupFailure) {
  Fixture f;
  SUNLinearSolver ls = make_eigen_dense_solver(f.ctx);
  Matrix M = newton_matrix(3);
  M.col(4).setZero();
  f.set(M, Vector::Ones());
  const int flag = SUNLinSolSetup(ls, f.A);
  EXPECT_EQ(flag, SUNLS_LUFACT_FAIL);
  EXPECT_GT(flag, 0) << "CVODE retries a positive (recoverable) setup failure";
  EXPECT_GE(SUNLinSolLastFlag(ls), 1);
  SUNLinSolFree(ls);
}

}  // namespace
}  // namespace fahv::sim
