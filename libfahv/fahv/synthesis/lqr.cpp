#include "fahv/synthesis/lqr.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <vector>

extern "C" {
// SLICOT SB02OD (Fortran 77): all arguments by reference, column-major arrays,
// the six CHARACTER*1 arguments' hidden lengths appended at the end.
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo,
             const char* jobl, const char* sort, const int* n, const int* m, const int* p,
             const double* a, const int* lda, const double* b, const int* ldb, const double* q,
             const int* ldq, const double* r, const int* ldr, const double* l, const int* ldl,
             double* rcond, double* x, const int* ldx, double* alfar, double* alfai, double* beta,
             double* s, const int* lds, double* t, const int* ldt, double* u, const int* ldu,
             const double* tol, int* iwork, double* dwork, const int* ldwork, int* bwork, int* info,
             std::size_t, std::size_t, std::size_t, std::size_t, std::size_t, std::size_t);
}

namespace fahv::synthesis {
namespace {

// ||A^T X + X A - X B K + Q||_F over the sum of the terms' norms, K = R^-1 B^T X.
double riccati_residual_rel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& X,
                            const Eigen::MatrixXd& K) {
  const Eigen::MatrixXd XBRB = X * B * K;
  const Eigen::MatrixXd resid = A.transpose() * X + X * A - XBRB + Q;
  return resid.norm() / ((A.transpose() * X).norm() + (X * A).norm() + XBRB.norm() + Q.norm());
}

// One Newton (Kleinman) step: X solves the Lyapunov equation
//   (A - B K)^T X + X (A - B K) + K^T R K + Q = 0
// (vectorized: (I kron Ac^T + Ac^T kron I) vec X = -vec(K^T R K + Q), n^2 unknowns).
Eigen::MatrixXd newton_step(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& K) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd Act = (A - B * K).transpose();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      L.block(i * n, j * n, n, n) += I(i, j) * Act;  // I kron Ac^T
      L.block(i * n, j * n, n, n) += Act(i, j) * I;  // Ac^T kron I
    }
  const Eigen::MatrixXd rhs = -(K.transpose() * R * K + Q);
  const Eigen::VectorXd v =
      L.fullPivLu().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), n * n));
  const Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(v.data(), n, n);
  return 0.5 * (X + X.transpose());
}

}  // namespace

LqrResult solve_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  // Eigen's default storage is column-major: .data() is what Fortran expects.
  Eigen::MatrixXd a = A, b = B, q = Q, r = R, l = Eigen::MatrixXd::Zero(n, m);
  Eigen::MatrixXd x(n, n);
  const int nn = 2 * n + m;
  std::vector<double> alfar(2 * n), alfai(2 * n), beta(2 * n);
  std::vector<double> s(static_cast<std::size_t>(nn) * nn), t(static_cast<std::size_t>(nn) * 2 * n),
      u(static_cast<std::size_t>(2 * n) * 2 * n);
  const int ldwork = std::max({7 * (2 * n + 1) + 16, 16 * n, 2 * n + m, 3 * m}) * 8;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(std::max({1, m, 2 * n})));
  std::vector<int> bwork(static_cast<std::size_t>(2 * n));
  const double tol = 0.0;  // default tolerance
  const int p = n, lds = nn, ldt = nn, ldu = 2 * n;
  LqrResult res;
  sb02od_("C", "B", "N", "U", "Z", "S", &n, &m, &p, a.data(), &n, b.data(), &n, q.data(), &n,
          r.data(), &m, l.data(), &n, &res.rcond, x.data(), &n, alfar.data(), alfai.data(),
          beta.data(), s.data(), &lds, t.data(), &ldt, u.data(), &ldu, &tol, iwork.data(),
          dwork.data(), &ldwork, bwork.data(), &res.info, 1, 1, 1, 1, 1, 1);
  if (res.info != 0)
    throw std::runtime_error("lqr: SLICOT SB02OD failed with INFO = " + std::to_string(res.info));

  res.X = 0.5 * (x + x.transpose());
  const Eigen::LLT<Eigen::MatrixXd> rl(R);
  res.K = rl.solve(B.transpose() * res.X);
  res.riccati_residual_rel = riccati_residual_rel(A, B, Q, res.X, res.K);
  // Heavy weights leave SB02OD's solution short of the residual check through
  // conditioning alone; Newton (Kleinman) steps from it converge quadratically
  // to the stabilizing solution, and the check below is applied unchanged.
  for (int step = 0; step < 4 && !(res.riccati_residual_rel < 1e-10); ++step) {
    const Eigen::MatrixXd X_next = newton_step(A, B, Q, R, res.K);
    const Eigen::MatrixXd K_next = rl.solve(B.transpose() * X_next);
    const double rel = riccati_residual_rel(A, B, Q, X_next, K_next);
    if (!(rel < res.riccati_residual_rel)) break;
    res.X = X_next;
    res.K = K_next;
    res.riccati_residual_rel = rel;
    x = X_next;
  }
  const Eigen::VectorXcd ev = (A - B * res.K).eigenvalues();
  res.max_real_eig_closed = ev.real().maxCoeff();
  std::ostringstream os;
  if (!(res.riccati_residual_rel < 1e-10))
    os << "lqr: relative Riccati residual " << res.riccati_residual_rel << " is not below 1e-10";
  else if (!((x - x.transpose()).norm() <= 1e-8 * x.norm()))
    os << "lqr: Riccati solution is not symmetric";
  else if (!(res.max_real_eig_closed < 0.0))
    os << "lqr: A - B K is not Hurwitz (max Re eig = " << res.max_real_eig_closed << ")";
  if (!os.str().empty()) throw std::runtime_error(os.str());
  return res;
}

}  // namespace fahv::synthesis
