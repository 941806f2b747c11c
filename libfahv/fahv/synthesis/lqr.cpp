#include "fahv/synthesis/lqr.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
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
  const Eigen::MatrixXd XBRB = res.X * B * res.K;
  const Eigen::MatrixXd resid = A.transpose() * res.X + res.X * A - XBRB + Q;
  res.riccati_residual_rel =
      resid.norm() / ((A.transpose() * res.X).norm() + (res.X * A).norm() + XBRB.norm() + Q.norm());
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
