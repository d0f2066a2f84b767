#pragma once
// Iterative linear solvers selected by name from fvSolution, with OpenFOAM's residual: the
// L1 norm of b - A x divided by the normalisation factor
//     n = sum_i ( |(A x)_i - (sumA)_i xbar| + |b_i - (sumA)_i xbar| ) + 1e-20,
// where sumA is the row sum of A and xbar the mean of x (so that logs compare line by line), and
// OpenFOAM's convergence test: converged when r < tolerance or r < relTol * r_initial, but never
// before minIter iterations.
//   PCG          preconditioned conjugate gradients (symmetric): DIC, FDIC, diagonal, none
//   PBiCGStab    preconditioned bi-conjugate gradients stabilised: DILU, diagonal, none
//   smoothSolver GaussSeidel / symGaussSeidel / DIC / DILU / DICGaussSeidel / DILUGaussSeidel
//                sweeps (nSweeps per residual check)
//   GAMG         hypre BoomerAMG preconditioning CG (symmetric) or BiCGStab (asymmetric); also as
//                a PCG/PBiCGStab preconditioner (`preconditioner GAMG;` or a dictionary)
//   direct       CHOLMOD (symmetric) or UMFPACK (asymmetric) sparse factorisation
// A solver object may keep set-up work between solves of matrices on the same pattern (the AMG
// hierarchy, the direct solvers' fill-reducing analysis): FvContext keeps one per field.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "froude/core/linear/csr_matrix.hpp"
#include "froude/core/linear/solver_controls.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

/// Set-up work a solver kept between solves (an AMG hierarchy): how often it was redone.
struct SetupStats {
    label setups = 0;          ///< hierarchies (factorisations) built
    label updates = 0;         ///< matrices seen
    double setup_seconds = 0;  ///< wall time spent building them
};

class LinearSolver {
public:
    explicit LinearSolver(SolverControls controls) : controls_(std::move(controls)) {}
    virtual ~LinearSolver() = default;
    /// Solves A x = b starting from x; returns OpenFOAM's performance record.
    virtual SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) = 0;
    const SolverControls& controls() const { return controls_; }
    /// Tolerances of the next solve (a field's Final controls, same solver and preconditioner).
    void set_controls(SolverControls c) { controls_ = std::move(c); }
    /// The set-up work kept between solves; zeros for solvers that keep none.
    virtual SetupStats setup_stats() const { return {}; }
    /// What the kept set-up was built from (a GAMG's matrix coefficients at its last hierarchy), for
    /// the restart file; empty for solvers that keep nothing. A restart hands it back before the first
    /// solve, so that the continued run rebuilds at the same solves as an uninterrupted one.
    virtual std::vector<scalar> kept_state() const { return {}; }
    virtual void restore_kept_state(std::vector<scalar> /*state*/) {}

protected:
    SolverControls controls_;
};

/// OpenFOAM's residual normalisation factor (see the file comment); `Ax` is A x.
scalar normalisation_factor(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, std::span<const scalar> Ax);

using LinearSolverRegistry = Registry<LinearSolver, const SolverControls&>;

/// Adds PCG, PBiCGStab, smoothSolver, GAMG and direct.
void register_linear_solvers(LinearSolverRegistry& r);

/// The solver the controls name, built from the registry (InputError listing the names otherwise).
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverRegistry& r, const SolverControls& controls);

}  // namespace froude
