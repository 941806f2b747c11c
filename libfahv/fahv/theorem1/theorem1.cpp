#include "fahv/theorem1/theorem1.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <sstream>
#include <stdexcept>

namespace fahv::theorem1 {
namespace {

using Mat = Eigen::MatrixXd;

Eigen::VectorXd symmetric_eigenvalues(const Mat& M) {
  return Eigen::SelfAdjointEigenSolver<Mat>(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly)
      .eigenvalues();
}

}  // namespace

void require_shapes(const Eigen::MatrixXd& Am, const Eigen::MatrixXd& B_bar) {
  if (Am.rows() != Am.cols() || B_bar.rows() != Am.rows() || B_bar.cols() < 1 ||
      B_bar.cols() >= Am.rows())
    throw std::invalid_argument("lmi: Am must be n x n and B n x m with 0 < m < n (got " +
                                std::to_string(Am.rows()) + "x" + std::to_string(Am.cols()) +
                                " and " + std::to_string(B_bar.rows()) + "x" +
                                std::to_string(B_bar.cols()) + ")");
}

Eigen::MatrixXd null_basis(const Eigen::MatrixXd& B_bar) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B_bar, Eigen::ComputeFullU);
  return svd.matrixU().rightCols(B_bar.rows() - B_bar.cols());
}

Eigen::MatrixXd schur_form(const Eigen::MatrixXd& Am, const Eigen::MatrixXd& Bt,
                           const Eigen::MatrixXd& P, double mu, double r) {
  const Eigen::Index n = Am.rows(), nt = Bt.cols();
  Mat F(nt + n, nt + n);
  F.topLeftCorner(nt, nt) =
      Bt.transpose() * (Am * P + P * Am.transpose() + mu * Mat::Identity(n, n)) * Bt;
  F.topRightCorner(nt, n) = Bt.transpose() * P;
  F.bottomLeftCorner(n, nt) = P * Bt;
  F.bottomRightCorner(n, n) = -(mu / (r * r)) * Mat::Identity(n, n);
  return F;
}

LmiCheck verify_lmi(const Eigen::MatrixXd& Am, const Eigen::MatrixXd& B_bar,
                    const Eigen::MatrixXd& P, double mu, double r) {
  require_shapes(Am, B_bar);
  if (P.rows() != Am.rows() || P.cols() != Am.rows())
    throw std::invalid_argument("lmi: P must be n x n like Am");
  const Eigen::Index n = Am.rows();
  LmiCheck c;
  c.mu = mu;
  const Mat Bt = null_basis(B_bar);
  const Mat Ps = 0.5 * (P + P.transpose());
  const Eigen::VectorXd eig_P = symmetric_eigenvalues(Ps);
  c.min_eig_P = eig_P.minCoeff();
  c.norm_P = eig_P.cwiseAbs().maxCoeff();
  if (mu > 0.0) {
    const double eps = 1.0 / mu;  // epsilon of Eq. 19
    const Mat X = Bt.transpose() *
                  (Am * Ps + Ps * Am.transpose() + eps * r * r * Ps * Ps +
                   (1.0 / eps) * Mat::Identity(n, n)) *
                  Bt;
    const Eigen::VectorXd eig_X = symmetric_eigenvalues(X);
    c.max_eig_X = eig_X.maxCoeff();
    c.norm_X = eig_X.cwiseAbs().maxCoeff();
    const Eigen::VectorXd eig_F = symmetric_eigenvalues(schur_form(Am, Bt, Ps, mu, r));
    c.max_eig_lmi = eig_F.maxCoeff();
    c.norm_lmi = eig_F.cwiseAbs().maxCoeff();
  }
  std::ostringstream os;
  os.precision(6);
  if (!(mu > 0.0))
    os << "mu = 1/epsilon = " << mu << " is not positive";
  else if (!(c.min_eig_P > 0.0))
    os << "P > 0 violated: min eig(P) = " << c.min_eig_P;
  else if (!(c.max_eig_X < 0.0))
    os << "X < 0 (Eq. 19) violated: max eig(X) = " << c.max_eig_X << " (should be < 0)";
  else if (!(c.max_eig_lmi < 0.0))
    os << "Schur-form LMI < 0 violated: max eig = " << c.max_eig_lmi << " (should be < 0)";
  c.diagnostic = os.str();
  c.passed = c.diagnostic.empty();
  return c;
}

}  // namespace fahv::theorem1
