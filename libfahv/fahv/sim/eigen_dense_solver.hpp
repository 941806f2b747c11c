// A SUNDIALS direct linear solver for CVODE's Newton systems (I - gamma J) dx
// = b of the 9-state model: LU with partial pivoting on a fixed-size Eigen
// matrix, on the SUNDIALS dense matrix CVODE builds. Same method as
// SUNLinSol_Dense; fixed-size code is several times faster at n = 9, and the
// linear algebra was a third of the integrator's time.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace fahv::sim {

/// A new solver (free it with SUNLinSolFree). Setup fails with the recoverable
/// SUNLS_LUFACT_FAIL for a singular matrix, as SUNLinSol_Dense does.
SUNLinearSolver make_eigen_dense_solver(SUNContext ctx);

}  // namespace fahv::sim
