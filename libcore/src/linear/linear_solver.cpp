#include "froude/core/linear/linear_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "froude/core/linear/preconditioner.hpp"
#include "krylov.hpp"
#include "linear_solvers.hpp"

namespace froude {

namespace {

constexpr scalar small = 1e-20;  // OpenFOAM's solverPerformance::small_

/// OpenFOAM's log name: the preconditioner's name, then the solver's ("DICPCG", "nonePCG").
std::string preconditioned_name(const SolverControls& c) { return c.preconditioner + c.solver; }

/// The preconditioner of a PCG or PBiCGStab solve: built for each matrix, except GAMG's, whose
/// hierarchy is kept between solves (see boomer_amg.hpp).
class PreconditionerHolder {
public:
    explicit PreconditionerHolder(const SolverControls& c) {
        if (c.preconditioner == "GAMG") settings_ = gamg_settings(c.preconditioner_dict);
    }
    krylov::PreconditionerSource source(const SolverControls& c, const CsrMatrix& A) {
        return [this, &c, &A]() -> const Preconditioner& {
            if (c.preconditioner == "GAMG") {
                if (!amg_) {
                    amg_ = std::make_unique<BoomerAmg>(settings_);
                    if (!restored_.empty()) amg_->restore_setup_values(std::move(restored_));
                }
                amg_->update(A);
                return *amg_;
            }
            built_ = make_preconditioner(c.preconditioner, A, c.where);
            return *built_;
        };
    }
    bool is_amg() const { return amg_ != nullptr; }
    /// Frees a per-matrix preconditioner after its solve (the AMG hierarchy stays).
    void release() { built_.reset(); }
    SetupStats stats() const { return amg_ ? amg_->stats() : SetupStats{}; }
    std::vector<scalar> kept_state() const { return amg_ ? amg_->setup_values() : std::vector<scalar>{}; }
    void restore_kept_state(std::vector<scalar> state) {
        if (amg_) amg_->restore_setup_values(std::move(state));
        else restored_ = std::move(state);
    }

private:
    std::vector<scalar> restored_;  ///< a restart's hierarchy coefficients, until the AMG exists
    BoomerAmgSettings settings_;
    std::unique_ptr<BoomerAmg> amg_;
    std::unique_ptr<Preconditioner> built_;
};

/// PCG and PBiCGStab: a Krylov iteration with the preconditioner the controls name.
template <auto Iteration>
class KrylovSolver final : public LinearSolver {
public:
    KrylovSolver(const SolverControls& c, const char* krylov_name) : LinearSolver(c), M_(c), krylov_name_(krylov_name) {}
    SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) override {
        SolveReport rep = Iteration(A, x, b, controls_, preconditioned_name(controls_), M_.source(controls_, A));
        M_.release();
        if (!noted_ && M_.is_amg()) {
            rep.note = gamg_note(controls_.field, krylov_name_);
            noted_ = true;
        }
        return rep;
    }
    SetupStats setup_stats() const override { return M_.stats(); }
    std::vector<scalar> kept_state() const override { return M_.kept_state(); }
    void restore_kept_state(std::vector<scalar> state) override { M_.restore_kept_state(std::move(state)); }

private:
    PreconditionerHolder M_;
    const char* krylov_name_;
    bool noted_ = false;
};

using Pcg = KrylovSolver<krylov::pcg>;
using PBiCGStab = KrylovSolver<krylov::pbicgstab>;

/// OpenFOAM's smoothers: Gauss-Seidel sweeps, incomplete-factorisation sweeps x += M^-1 (b - A x),
/// or one of each (DICGaussSeidel, DILUGaussSeidel).
class SmoothSolver final : public LinearSolver {
public:
    static constexpr std::array names{"GaussSeidel", "symGaussSeidel", "DIC", "FDIC", "DILU", "DICGaussSeidel", "DILUGaussSeidel"};

    explicit SmoothSolver(const SolverControls& c) : LinearSolver(c) {
        const std::string& s = controls_.smoother;
        if (std::find(names.begin(), names.end(), s) == names.end()) {
            InputErrorInfo info;
            if (controls_.where) info.pos = controls_.where->value_pos();
            info.message = s.empty() ? "smoothSolver needs a smoother" : "unknown smoother '" + s + "'";
            info.key_path = "solvers / " + controls_.field;
            info.choices.assign(names.begin(), names.end());
            const std::string guess = did_you_mean(s, info.choices);
            if (!guess.empty()) info.hint = "did you mean '" + guess + "'?";
            throw InputError(std::move(info));
        }
        gauss_seidel_ = s.find("GaussSeidel") != std::string::npos;
        if (s.starts_with("DIC") || s.starts_with("FDIC")) incomplete_ = "DIC";
        if (s.starts_with("DILU")) incomplete_ = "DILU";
    }
    SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) override {
        const std::size_t n = x.size();
        std::vector<scalar> Ax(n), r(n), w(n);
        auto [rep, norm] = krylov::start(A, x, b, controls_, "smoothSolver", Ax, r);
        const bool symmetric = controls_.smoother == "symGaussSeidel";
        if (controls_.min_iter > 0 || !krylov::converged(controls_, rep.initial_residual, rep.final_residual, 0)) {
            const auto M = incomplete_.empty() ? nullptr : make_preconditioner(incomplete_, A, controls_.where);
            do {
                for (label sweep = 0; sweep < controls_.n_sweeps; ++sweep) {
                    if (M) {
                        krylov::residual(A, x, b, Ax, r);
                        M->precondition(r, w);
                        for (std::size_t i = 0; i < n; ++i) x[i] += w[i];
                    }
                    if (gauss_seidel_) gauss_seidel(A, x, b, 1, symmetric);
                }
                krylov::residual(A, x, b, Ax, r);
                rep.final_residual = krylov::sum_mag(A, r) / norm;
                rep.iterations += controls_.n_sweeps;
            } while ((rep.iterations < controls_.max_iter && !krylov::converged(controls_, rep.initial_residual, rep.final_residual, rep.iterations)) ||
                     rep.iterations < controls_.min_iter);
        }
        rep.converged = krylov::converged(controls_, rep.initial_residual, rep.final_residual, rep.iterations);
        return rep;
    }

private:
    bool gauss_seidel_ = false;
    std::string incomplete_;
};

}  // namespace

scalar normalisation_factor(const CsrMatrix& A, std::span<const scalar> x, std::span<const scalar> b, std::span<const scalar> Ax) {
    const std::vector<scalar> sum_a = A.row_sums();
    const Communicator& comm = A.comm();
    const scalar n_total = comm.sum(static_cast<scalar>(x.size()));
    const scalar mean = n_total > 0 ? comm.sum(std::accumulate(x.begin(), x.end(), 0.0)) / n_total : 0;
    scalar n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) n += std::abs(Ax[i] - sum_a[i] * mean) + std::abs(b[i] - sum_a[i] * mean);
    return comm.sum(n) + small;
}

void register_linear_solvers(LinearSolverRegistry& r) {
    r.add("PCG", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<Pcg>(c, "CG"); },
          ParamSchema("PCG", "preconditioned conjugate gradients (symmetric matrices)")
              .optional("preconditioner", ParamKind::word, "none", "DIC, FDIC, diagonal, GAMG or none"));
    r.add("PBiCGStab", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<PBiCGStab>(c, "BiCGStab"); },
          ParamSchema("PBiCGStab", "preconditioned bi-conjugate gradients stabilised (any matrix)")
              .optional("preconditioner", ParamKind::word, "none", "DILU, diagonal, GAMG or none"));
    r.add("smoothSolver", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<SmoothSolver>(c); },
          ParamSchema("smoothSolver", "repeated smoother sweeps")
              .required("smoother", ParamKind::word, "GaussSeidel, symGaussSeidel, DIC, DILU, DICGaussSeidel or DILUGaussSeidel"));
    register_gamg_solver(r);
    register_direct_solver(r);
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverRegistry& r, const SolverControls& c) {
    if (!c.where) {
        FROUDE_REQUIRE(r.contains(c.solver), "unknown linear solver " + c.solver);
        return r.create(c.solver, Entry(c.solver, false, {}, Tokens{}), c);
    }
    return r.create(c.solver, *c.where, c);
}

}  // namespace froude
