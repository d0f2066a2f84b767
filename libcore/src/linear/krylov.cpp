#include "krylov.hpp"

#include <cmath>

#include "froude/core/linear/linear_solver.hpp"

namespace froude::krylov {

namespace {

constexpr scalar small = 1e-20;    // OpenFOAM's solverPerformance::small_
constexpr scalar vsmall = 1e-300;  // below this a scalar product means breakdown

/// a . b over every process of A's system.
scalar dot(const CsrMatrix& A, std::span<const scalar> a, std::span<const scalar> b) {
    scalar s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return A.comm().sum(s);
}

bool iterate_again(const SolverControls& c, const SolveReport& rep) {
    return (rep.iterations < c.max_iter && !converged(c, rep.initial_residual, rep.final_residual, rep.iterations)) ||
           rep.iterations < c.min_iter;
}

}  // namespace

bool converged(const SolverControls& c, scalar initial, scalar current, label iterations) {
    if (iterations < c.min_iter) return false;
    return current < c.tolerance || (c.rel_tol > small && current < c.rel_tol * initial);
}

scalar sum_mag(const CsrMatrix& A, std::span<const scalar> v) {
    scalar s = 0;
    for (scalar x : v) s += std::abs(x);
    return A.comm().sum(s);
}

void residual(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, std::span<scalar> Ax, std::span<scalar> r) {
    A.multiply(x, Ax);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = b[i] - Ax[i];
}

Start start(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, const SolverControls& c, std::string name,
            std::span<scalar> Ax, std::span<scalar> r) {
    residual(A, x, b, Ax, r);
    const scalar norm = normalisation_factor(A, x, b, Ax);
    SolveReport rep{std::move(name), c.field, sum_mag(A, r) / norm, 0, 0, false, {}};
    rep.final_residual = rep.initial_residual;
    return {std::move(rep), norm};
}

SolveReport pcg(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b, const SolverControls& c, std::string name,
                const PreconditionerSource& source) {
    const std::size_t n = x.size();
    std::vector<scalar> wA(n), rA(n), pA(n);
    auto [rep, norm] = start(A, x, b, c, std::move(name), wA, rA);
    if (c.min_iter > 0 || !converged(c, rep.initial_residual, rep.final_residual, 0)) {
        const Preconditioner& M = source();
        scalar wArA = 0;
        do {
            const scalar wArA_old = wArA;
            M.precondition(rA, wA);
            wArA = dot(A, wA, rA);
            if (rep.iterations == 0) {
                pA = wA;
            } else {
                const scalar beta = wArA / wArA_old;
                for (std::size_t i = 0; i < n; ++i) pA[i] = wA[i] + beta * pA[i];
            }
            const scalar wApA = A.comm().sum(A.multiply_dot(pA, wA));
            if (std::abs(wApA) / norm < vsmall) break;
            const scalar alpha = wArA / wApA;
            scalar sum_r = 0;
            for (std::size_t i = 0; i < n; ++i) {
                x[i] += alpha * pA[i];
                rA[i] -= alpha * wA[i];
                sum_r += std::abs(rA[i]);
            }
            rep.final_residual = A.comm().sum(sum_r) / norm;
            ++rep.iterations;
        } while (iterate_again(c, rep));
    }
    rep.converged = converged(c, rep.initial_residual, rep.final_residual, rep.iterations);
    return rep;
}

SolveReport pbicgstab(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b, const SolverControls& c, std::string name,
                      const PreconditionerSource& source) {
    const std::size_t n = x.size();
    std::vector<scalar> yA(n), rA(n), pA(n), AyA(n), sA(n), zA(n), tA(n);
    auto [rep, norm] = start(A, x, b, c, std::move(name), yA, rA);
    if (c.min_iter > 0 || !converged(c, rep.initial_residual, rep.final_residual, 0)) {
        const Preconditioner& M = source();
        const std::vector<scalar> rA0 = rA;
        scalar rA0rA = 0, alpha = 0, omega = 0;
        do {
            const scalar rA0rA_old = rA0rA;
            rA0rA = dot(A, rA0, rA);
            if (std::abs(rA0rA) < vsmall) break;
            if (rep.iterations == 0) {
                pA = rA;
            } else {
                if (std::abs(omega) < vsmall) break;
                const scalar beta = (rA0rA / rA0rA_old) * (alpha / omega);
                for (std::size_t i = 0; i < n; ++i) pA[i] = rA[i] + beta * (pA[i] - omega * AyA[i]);
            }
            M.precondition(pA, yA);
            A.multiply(yA, AyA);
            alpha = rA0rA / dot(A, rA0, AyA);
            for (std::size_t i = 0; i < n; ++i) sA[i] = rA[i] - alpha * AyA[i];
            rep.final_residual = sum_mag(A, sA) / norm;
            if (converged(c, rep.initial_residual, rep.final_residual, rep.iterations + 1)) {
                for (std::size_t i = 0; i < n; ++i) x[i] += alpha * yA[i];
                ++rep.iterations;
                break;
            }
            M.precondition(sA, zA);
            A.multiply(zA, tA);
            const scalar tAtA = dot(A, tA, tA);
            omega = dot(A, tA, sA) / tAtA;
            for (std::size_t i = 0; i < n; ++i) {
                x[i] += alpha * yA[i] + omega * zA[i];
                rA[i] = sA[i] - omega * tA[i];
            }
            rep.final_residual = sum_mag(A, rA) / norm;
            ++rep.iterations;
        } while (iterate_again(c, rep));
    }
    rep.converged = converged(c, rep.initial_residual, rep.final_residual, rep.iterations);
    return rep;
}

}  // namespace froude::krylov
