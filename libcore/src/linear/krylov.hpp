#pragma once
// The Krylov iterations behind PCG, PBiCGStab and GAMG (private to the linear-solver files), with
// OpenFOAM's residual, normalisation and convergence test (see linear_solver.hpp). The
// preconditioner is asked for only when an iteration is needed, so a system that has already
// converged costs no set-up (an AMG hierarchy, an incomplete factorisation).
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "froude/core/linear/csr_matrix.hpp"
#include "froude/core/linear/preconditioner.hpp"
#include "froude/core/linear/solver_controls.hpp"
#include "froude/core/output/log.hpp"

namespace froude::krylov {

using PreconditionerSource = std::function<const Preconditioner&()>;

/// OpenFOAM's test: r < tolerance, or r < relTol r0, never before minIter iterations.
bool converged(const SolverControls& c, scalar initial, scalar current, label iterations);

/// sum |v_i| over every process of A's system.
scalar sum_mag(const CsrMatrix& A, std::span<const scalar> v);

/// r = b - A x (Ax = A x on return)
void residual(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, std::span<scalar> Ax, std::span<scalar> r);

/// The start of every solve: r = b - A x (A x left in `Ax`), OpenFOAM's normalisation factor,
/// and the report holding the initial residual (final = initial, no iterations yet).
struct Start {
    SolveReport report;
    scalar norm;
};
Start start(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, const SolverControls& c, std::string name,
            std::span<scalar> Ax, std::span<scalar> r);

/// Preconditioned conjugate gradients (A symmetric, M symmetric); `name` is the log's solver name.
SolveReport pcg(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b, const SolverControls& c, std::string name,
                const PreconditionerSource& M);

/// Preconditioned bi-conjugate gradients stabilised (any A).
SolveReport pbicgstab(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b, const SolverControls& c, std::string name,
                      const PreconditionerSource& M);

}  // namespace froude::krylov
