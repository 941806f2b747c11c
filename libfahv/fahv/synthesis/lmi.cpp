#include "fahv/synthesis/lmi.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <new>
#include <sstream>
#include <stdexcept>
#include <vector>

extern "C" {
#include <csdp/declarations.h>
}

namespace fahv::synthesis {
namespace {

using Mat = Eigen::MatrixXd;

// The sizes of the problem for n states and m inputs (9 and 2 for the paper's
// design, 11 and 2 with the two integral states of asmc_integral).
struct Dims {
  int n = 0;   // states
  int nt = 0;  // n - m = dim null(B^T)
  int l = 0;   // nt + n, the Schur-form size
  int num_p = 0;
  int mu_var = 0;  // CSDP's y index of mu (1-based)
  int t_var = 0;   // ... of t
  int num_vars = 0;
  Dims(int states, int inputs)
      : n(states),
        nt(states - inputs),
        l(2 * states - inputs),
        num_p(states * (states + 1) / 2),
        mu_var(num_p + 1),
        t_var(num_p + 2),
        num_vars(num_p + 2) {}
};

// Symmetric basis matrix E for the v-th entry (0-based) of P's upper triangle.
void p_entry(int n, int v, int& j, int& k) {
  for (j = 0; j < n; ++j) {
    const int row_len = n - j;
    if (v < row_len) {
      k = j + v;
      return;
    }
    v -= row_len;
  }
}

// ---- owners of CSDP's C allocations ------------------------------------------
// CSDP takes and returns plain C structures allocated with malloc/calloc and
// frees them with free_mat() and free(); these owners do the same when they
// go out of scope, whatever path the solve takes.

template <typename T>
T* csdp_calloc(std::size_t n) {
  auto* p = static_cast<T*>(std::calloc(n, sizeof(T)));
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

struct SparseBlockFree {
  void operator()(sparseblock* b) const {
    std::free(b->entries);
    std::free(b->iindices);
    std::free(b->jindices);
    std::free(b);
  }
};
using SparseBlockPtr = std::unique_ptr<sparseblock, SparseBlockFree>;

// A block matrix: C (built here) or X, Z (allocated by initsoln).
class BlockMatrixOwner {
 public:
  BlockMatrixOwner() = default;
  ~BlockMatrixOwner() {
    if (m_.blocks != nullptr) free_mat(m_);
  }
  BlockMatrixOwner(const BlockMatrixOwner&) = delete;
  BlockMatrixOwner& operator=(const BlockMatrixOwner&) = delete;
  blockmatrix& get() { return m_; }

 private:
  blockmatrix m_{0, nullptr};
};

// A malloc'ed array of doubles, 1-based as CSDP indexes it: a (built here) or
// y (allocated by initsoln, hence the address handed out).
class DoubleArrayOwner {
 public:
  DoubleArrayOwner() = default;
  explicit DoubleArrayOwner(std::size_t n) : p_(csdp_calloc<double>(n)) {}
  ~DoubleArrayOwner() { std::free(p_); }
  DoubleArrayOwner(const DoubleArrayOwner&) = delete;
  DoubleArrayOwner& operator=(const DoubleArrayOwner&) = delete;
  double* get() const { return p_; }
  double** address() { return &p_; }

 private:
  double* p_ = nullptr;
};

// The constraint matrices A_1..A_k, each a linked list of sparse blocks.
class ConstraintsOwner {
 public:
  explicit ConstraintsOwner(int k)
      : k_(k), c_(csdp_calloc<constraintmatrix>(static_cast<std::size_t>(k) + 1)) {}
  ~ConstraintsOwner() {
    for (int i = 1; i <= k_; ++i) {
      for (sparseblock* b = c_[i].blocks; b != nullptr;) {
        sparseblock* next = b->next;
        SparseBlockFree{}(b);
        b = next;
      }
    }
    std::free(c_);
  }
  ConstraintsOwner(const ConstraintsOwner&) = delete;
  ConstraintsOwner& operator=(const ConstraintsOwner&) = delete;

  // Takes the blocks of constraint i (null ones skipped), linked in the order
  // given, which must be increasing block number (CSDP requires it).
  void set(int i, std::array<SparseBlockPtr, 3> blocks) {
    for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) {
      if (!*it) continue;
      (*it)->next = c_[i].blocks;
      c_[i].blocks = it->release();
    }
  }
  constraintmatrix* get() const { return c_; }

 private:
  int k_;
  constraintmatrix* c_;
};

// A sparse block of one constraint matrix, upper triangle, 1-based (CSDP);
// null when the block is all zero.
SparseBlockPtr make_block(int constraint, int blocknum, int blocksize, const Eigen::MatrixXd& M,
                          bool diag) {
  std::vector<int> is, js;
  std::vector<double> vs;
  for (int j = 0; j < M.cols(); ++j)
    for (int i = 0; i <= j; ++i) {
      if (diag && i != j) continue;
      if (M(i, j) != 0.0) {
        is.push_back(i + 1);
        js.push_back(j + 1);
        vs.push_back(M(i, j));
      }
    }
  if (vs.empty()) return nullptr;
  SparseBlockPtr b(csdp_calloc<sparseblock>(1));
  const std::size_t ne = vs.size();
  b->numentries = static_cast<int>(ne);
  b->entries = csdp_calloc<double>(ne + 1);
  b->iindices = csdp_calloc<int>(ne + 1);
  b->jindices = csdp_calloc<int>(ne + 1);
  for (std::size_t e = 0; e < ne; ++e) {
    b->entries[e + 1] = vs[e];
    b->iindices[e + 1] = is[e];
    b->jindices[e + 1] = js[e];
  }
  b->blocknum = blocknum;
  b->blocksize = blocksize;
  b->constraintnum = constraint;
  b->issparse = 1;
  b->next = nullptr;
  b->nextbyblock = nullptr;
  return b;
}

// CSDP prints its iteration log on stdout; this silences fd 1 around the call.
class StdoutSilencer {
 public:
  StdoutSilencer() {
    std::fflush(stdout);
    saved_ = dup(STDOUT_FILENO);
    const int devnull = open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && devnull >= 0) dup2(devnull, STDOUT_FILENO);
    if (devnull >= 0) close(devnull);
  }
  ~StdoutSilencer() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      dup2(saved_, STDOUT_FILENO);
      close(saved_);
    }
  }
  StdoutSilencer(const StdoutSilencer&) = delete;
  StdoutSilencer& operator=(const StdoutSilencer&) = delete;

 private:
  int saved_ = -1;
};

std::mutex& csdp_mutex() {  // CSDP and the stdout redirection are process-global
  static std::mutex m;
  return m;
}

}  // namespace

namespace {

// Primal data of CSDP: max tr(C X) s.t. tr(A_i X) = a_i, X >= 0; its dual
// min a^T y s.t. sum y_i A_i - C >= 0 is our problem with y = (P, mu, t).
// Block 1: -F(P, mu) - t I >= 0 (16x16); block 2: P - t I >= 0 (9x9);
// block 3 (diagonal 1x1): 1 - trace(P) - mu >= 0.
constexpr int kNumBlocks = 3;

struct SdpProblem {
  explicit SdpProblem(const Dims& d)
      : dims(d), a(static_cast<std::size_t>(d.num_vars) + 1), constraints(d.num_vars) {}
  Dims dims;
  BlockMatrixOwner C;
  DoubleArrayOwner a;
  ConstraintsOwner constraints;
  int sdp_size() const { return dims.l + dims.n + 1; }  // n of CSDP: the sum of the block sizes
};

// Blocks 1-3 of the constraint matrix A_v of variable v (1..kNumVars: the
// entries of P's upper triangle, then mu, then t).
std::array<Mat, kNumBlocks> constraint_blocks(const Dims& d, int v, const Mat& Am, const Mat& Bt,
                                              double r) {
  Mat b1 = Mat::Zero(d.l, d.l), b2 = Mat::Zero(d.n, d.n), b3 = Mat::Zero(1, 1);
  if (v <= d.num_p) {
    int j = 0, k = 0;
    p_entry(d.n, v - 1, j, k);
    Mat E = Mat::Zero(d.n, d.n);
    E(j, k) = 1.0;
    E(k, j) = 1.0;
    b1 = -theorem1::schur_form(Am, Bt, E, 0.0, r);
    b2 = E;
    if (j == k) b3(0, 0) = -1.0;
  } else if (v == d.mu_var) {
    b1 = -theorem1::schur_form(Am, Bt, Mat::Zero(d.n, d.n), 1.0, r);
    b3(0, 0) = -1.0;
  } else {  // t
    b1 = -Mat::Identity(d.l, d.l);
    b2 = -Mat::Identity(d.n, d.n);
  }
  return {b1, b2, b3};
}

void build_problem(const Mat& Am, const Mat& Bt, double r, SdpProblem& prob) {
  const Dims& d = prob.dims;
  const int l = d.l, n = d.n;
  blockmatrix& C = prob.C.get();
  C.blocks = csdp_calloc<blockrec>(kNumBlocks + 1);
  C.nblocks = kNumBlocks;
  C.blocks[1].blockcategory = MATRIX;
  C.blocks[1].blocksize = l;
  C.blocks[1].data.mat = csdp_calloc<double>(static_cast<std::size_t>(l) * l);
  C.blocks[2].blockcategory = MATRIX;
  C.blocks[2].blocksize = n;
  C.blocks[2].data.mat = csdp_calloc<double>(static_cast<std::size_t>(n) * n);
  C.blocks[3].blockcategory = DIAG;
  C.blocks[3].blocksize = 1;
  C.blocks[3].data.vec = csdp_calloc<double>(2);
  C.blocks[3].data.vec[1] = -1.0;  // -C = +1 in the normalization row

  prob.a.get()[d.t_var] = -1.0;  // min -t
  for (int v = 1; v <= d.num_vars; ++v) {
    const auto b = constraint_blocks(d, v, Am, Bt, r);
    prob.constraints.set(v, {make_block(v, 1, l, b[0], false), make_block(v, 2, n, b[1], false),
                             make_block(v, 3, 1, b[2], true)});
  }
}

struct SdpResult {
  int status = -1;  // easy_sdp's return code
  Mat P;
  double mu = 0.0;
  double t = 0.0;
};

SdpResult solve_problem(SdpProblem& prob) {
  const Dims& d = prob.dims;
  BlockMatrixOwner X, Z;
  DoubleArrayOwner y;
  double pobj = 0.0, dobj = 0.0;
  SdpResult res;
  res.P = Mat::Zero(d.n, d.n);
  {
    const std::lock_guard<std::mutex> lock(csdp_mutex());
    const StdoutSilencer quiet;
    initsoln(prob.sdp_size(), d.num_vars, prob.C.get(), prob.a.get(), prob.constraints.get(),
             &X.get(), y.address(), &Z.get());
    res.status =
        easy_sdp(prob.sdp_size(), d.num_vars, prob.C.get(), prob.a.get(), prob.constraints.get(),
                 0.0, &X.get(), y.address(), &Z.get(), &pobj, &dobj);
  }
  for (int v = 1; v <= d.num_p; ++v) {
    int j = 0, k = 0;
    p_entry(d.n, v - 1, j, k);
    res.P(j, k) = res.P(k, j) = y.get()[v];
  }
  res.mu = y.get()[d.mu_var];
  res.t = y.get()[d.t_var];
  return res;
}

// Normalizes to lambda_min(P) = 1 (homogeneity of the LMI), verifies in
// double precision and decides feasibility.
void verify_solution(const Mat& Am, const Mat& B_bar, double r, SdpResult res, LmiSolution& sol) {
  sol.csdp_status = res.status;
  sol.t = res.t;
  const double pmin = Eigen::SelfAdjointEigenSolver<Mat>(res.P).eigenvalues().minCoeff();
  if (pmin > 0.0 && std::isfinite(pmin)) {
    res.P /= pmin;
    res.mu /= pmin;
  }
  sol.P_bar = res.P;
  sol.mu = res.mu;
  sol.check = verify_lmi(Am, B_bar, res.P, res.mu, r);
  const bool status_ok = sol.csdp_status == 0 || sol.csdp_status == 3;
  sol.feasible = status_ok && sol.t > sol.t_tolerance && sol.check.passed;
}

}  // namespace

LmiSolution solve_lmi(const Eigen::MatrixXd& Am, const Eigen::MatrixXd& B_bar, double r,
                      double feasibility_tolerance) {
  theorem1::require_shapes(Am, B_bar);
  LmiSolution sol;
  sol.r = r;
  sol.t_tolerance = feasibility_tolerance * std::min(1.0, 1.0 / (r * r));
  SdpProblem prob(Dims(static_cast<int>(Am.rows()), static_cast<int>(B_bar.cols())));
  build_problem(Am, null_basis(B_bar), r, prob);
  verify_solution(Am, B_bar, r, solve_problem(prob), sol);
  return sol;
}

MarginResult find_margin(const Eigen::MatrixXd& Am, const Eigen::MatrixXd& B_bar, double initial_r,
                         double relative_tolerance, double feasibility_tolerance) {
  MarginResult m;
  auto solve = [&](double r) {
    ++m.sdp_solves;
    return solve_lmi(Am, B_bar, r, feasibility_tolerance);
  };
  LmiSolution lo_sol = solve(initial_r);
  double lo = 0.0, hi = 0.0;
  if (lo_sol.feasible) {
    lo = initial_r;
    for (int i = 0;; ++i) {
      if (i == 60)
        throw std::runtime_error("lmi: feasible for every r up to " + std::to_string(lo));
      LmiSolution s = solve(2.0 * lo);
      if (!s.feasible) {
        hi = 2.0 * lo;
        break;
      }
      lo *= 2.0;
      lo_sol = s;
    }
  } else {
    hi = initial_r;
    for (int i = 0;; ++i) {
      if (i == 60) {
        std::ostringstream os;
        os << "lmi: Theorem 1 LMI infeasible for every r down to " << hi
           << " (last check: " << lo_sol.check.diagnostic << ", t = " << lo_sol.t
           << ", CSDP status " << lo_sol.csdp_status << ")";
        throw std::runtime_error(os.str());
      }
      LmiSolution s = solve(0.5 * hi);
      if (s.feasible) {
        lo = 0.5 * hi;
        lo_sol = s;
        break;
      }
      hi *= 0.5;
      lo_sol = s;
    }
  }
  while (hi / lo - 1.0 > relative_tolerance) {
    const double mid = std::sqrt(lo * hi);
    LmiSolution s = solve(mid);
    if (s.feasible) {
      lo = mid;
      lo_sol = s;
    } else {
      hi = mid;
    }
  }
  m.r_margin = lo;
  m.r_infeasible = hi;
  m.at_margin = lo_sol;
  return m;
}

}  // namespace fahv::synthesis
