#include "froude/core/linear/linear_solver.hpp"

#include <cmath>
#include <numeric>

#include "froude/core/linear/preconditioner.hpp"

namespace froude {

namespace {

constexpr scalar small = 1e-20;    // OpenFOAM's solverPerformance::small_
constexpr scalar vsmall = 1e-300;  // below this a scalar product means breakdown

scalar sum_mag(std::span<const scalar> v) {
    scalar s = 0;
    for (scalar x : v) s += std::abs(x);
    return s;
}

scalar dot(std::span<const scalar> a, std::span<const scalar> b) {
    scalar s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

/// r = b - A x
void residual(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, std::vector<scalar>& Ax, std::vector<scalar>& r) {
    A.multiply(x, Ax);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = b[i] - Ax[i];
}

/// OpenFOAM's log name: the preconditioner's name, then the solver's ("DICPCG", "nonePCG").
std::string preconditioned_name(const SolverControls& c) { return c.preconditioner + c.solver; }

class Pcg final : public LinearSolver {
public:
    using LinearSolver::LinearSolver;
    SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) const override {
        const std::size_t n = x.size();
        std::vector<scalar> wA(n), rA(n), pA(n);
        residual(A, x, b, wA, rA);
        const scalar norm = normalisation_factor(A, x, b, wA);
        SolveReport rep{preconditioned_name(controls_), controls_.field, sum_mag(rA) / norm, 0, 0, false};
        rep.final_residual = rep.initial_residual;
        if (controls_.min_iter > 0 || !converged(rep.initial_residual, rep.final_residual, 0)) {
            const auto M = make_preconditioner(controls_.preconditioner, A, controls_.where);
            scalar wArA = 0;
            do {
                const scalar wArA_old = wArA;
                M->precondition(rA, wA);
                wArA = dot(wA, rA);
                if (rep.iterations == 0) {
                    pA = wA;
                } else {
                    const scalar beta = wArA / wArA_old;
                    for (std::size_t i = 0; i < n; ++i) pA[i] = wA[i] + beta * pA[i];
                }
                const scalar wApA = A.multiply_dot(pA, wA);
                if (std::abs(wApA) / norm < vsmall) break;
                const scalar alpha = wArA / wApA;
                scalar sum_r = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    x[i] += alpha * pA[i];
                    rA[i] -= alpha * wA[i];
                    sum_r += std::abs(rA[i]);
                }
                rep.final_residual = sum_r / norm;
            } while ((++rep.iterations < controls_.max_iter && !converged(rep.initial_residual, rep.final_residual, rep.iterations)) ||
                     rep.iterations < controls_.min_iter);
        }
        rep.converged = converged(rep.initial_residual, rep.final_residual, rep.iterations);
        return rep;
    }
};

class PBiCGStab final : public LinearSolver {
public:
    using LinearSolver::LinearSolver;
    SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) const override {
        const std::size_t n = x.size();
        std::vector<scalar> yA(n), rA(n), pA(n), AyA(n), sA(n), zA(n), tA(n);
        residual(A, x, b, yA, rA);
        const scalar norm = normalisation_factor(A, x, b, yA);
        SolveReport rep{preconditioned_name(controls_), controls_.field, sum_mag(rA) / norm, 0, 0, false};
        rep.final_residual = rep.initial_residual;
        if (controls_.min_iter > 0 || !converged(rep.initial_residual, rep.final_residual, 0)) {
            const auto M = make_preconditioner(controls_.preconditioner, A, controls_.where);
            const std::vector<scalar> rA0 = rA;
            scalar rA0rA = 0, alpha = 0, omega = 0;
            do {
                const scalar rA0rA_old = rA0rA;
                rA0rA = dot(rA0, rA);
                if (std::abs(rA0rA) < vsmall) break;
                if (rep.iterations == 0) {
                    pA = rA;
                } else {
                    if (std::abs(omega) < vsmall) break;
                    const scalar beta = (rA0rA / rA0rA_old) * (alpha / omega);
                    for (std::size_t i = 0; i < n; ++i) pA[i] = rA[i] + beta * (pA[i] - omega * AyA[i]);
                }
                M->precondition(pA, yA);
                A.multiply(yA, AyA);
                alpha = rA0rA / dot(rA0, AyA);
                for (std::size_t i = 0; i < n; ++i) sA[i] = rA[i] - alpha * AyA[i];
                rep.final_residual = sum_mag(sA) / norm;
                if (converged(rep.initial_residual, rep.final_residual, rep.iterations + 1)) {
                    for (std::size_t i = 0; i < n; ++i) x[i] += alpha * yA[i];
                    ++rep.iterations;
                    break;
                }
                M->precondition(sA, zA);
                A.multiply(zA, tA);
                const scalar tAtA = dot(tA, tA);
                omega = dot(tA, sA) / tAtA;
                for (std::size_t i = 0; i < n; ++i) {
                    x[i] += alpha * yA[i] + omega * zA[i];
                    rA[i] = sA[i] - omega * tA[i];
                }
                rep.final_residual = sum_mag(rA) / norm;
            } while ((++rep.iterations < controls_.max_iter && !converged(rep.initial_residual, rep.final_residual, rep.iterations)) ||
                     rep.iterations < controls_.min_iter);
        }
        rep.converged = converged(rep.initial_residual, rep.final_residual, rep.iterations);
        return rep;
    }
};

class SmoothSolver final : public LinearSolver {
public:
    explicit SmoothSolver(const SolverControls& c) : LinearSolver(c) {
        if (controls_.smoother != "GaussSeidel" && controls_.smoother != "symGaussSeidel") {
            InputErrorInfo info;
            if (controls_.where) info.pos = controls_.where->value_pos();
            info.message = controls_.smoother.empty() ? "smoothSolver needs a smoother" : "unknown smoother '" + controls_.smoother + "'";
            info.key_path = "solvers / " + controls_.field;
            info.choices = {"GaussSeidel", "symGaussSeidel"};
            throw InputError(std::move(info));
        }
    }
    SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) const override {
        const std::size_t n = x.size();
        std::vector<scalar> Ax(n), r(n);
        residual(A, x, b, Ax, r);
        const scalar norm = normalisation_factor(A, x, b, Ax);
        SolveReport rep{"smoothSolver", controls_.field, sum_mag(r) / norm, 0, 0, false};
        rep.final_residual = rep.initial_residual;
        const bool symmetric = controls_.smoother == "symGaussSeidel";
        if (controls_.min_iter > 0 || !converged(rep.initial_residual, rep.final_residual, 0)) {
            do {
                gauss_seidel(A, x, b, controls_.n_sweeps, symmetric);
                residual(A, x, b, Ax, r);
                rep.final_residual = sum_mag(r) / norm;
            } while (((rep.iterations += controls_.n_sweeps) < controls_.max_iter &&
                      !converged(rep.initial_residual, rep.final_residual, rep.iterations)) ||
                     rep.iterations < controls_.min_iter);
        }
        rep.converged = converged(rep.initial_residual, rep.final_residual, rep.iterations);
        return rep;
    }
};

}  // namespace

bool LinearSolver::converged(scalar initial, scalar current, label iterations) const {
    if (iterations < controls_.min_iter) return false;
    return current < controls_.tolerance || (controls_.rel_tol > small && current < controls_.rel_tol * initial);
}

scalar normalisation_factor(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, std::span<const scalar> Ax) {
    const std::vector<scalar> sum_a = A.row_sums();
    const scalar mean = x.empty() ? 0 : std::accumulate(x.begin(), x.end(), 0.0) / static_cast<scalar>(x.size());
    scalar n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) n += std::abs(Ax[i] - sum_a[i] * mean) + std::abs(b[i] - sum_a[i] * mean);
    return n + small;
}

void register_linear_solvers(LinearSolverRegistry& r) {
    r.add("PCG", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<Pcg>(c); },
          ParamSchema("PCG", "preconditioned conjugate gradients (symmetric matrices)")
              .optional("preconditioner", ParamKind::word, "none", "DIC, FDIC, diagonal or none"));
    r.add("PBiCGStab", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<PBiCGStab>(c); },
          ParamSchema("PBiCGStab", "preconditioned bi-conjugate gradients stabilised (any matrix)")
              .optional("preconditioner", ParamKind::word, "none", "DILU, diagonal or none"));
    r.add("smoothSolver", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<SmoothSolver>(c); },
          ParamSchema("smoothSolver", "repeated smoother sweeps").required("smoother", ParamKind::word, "GaussSeidel or symGaussSeidel"));
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverRegistry& r, const SolverControls& c) {
    if (!c.where) {
        FROUDE_REQUIRE(r.contains(c.solver), "unknown linear solver " + c.solver);
        return r.create(c.solver, Entry(c.solver, false, {}, Tokens{}), c);
    }
    return r.create(c.solver, *c.where, c);
}

}  // namespace froude
