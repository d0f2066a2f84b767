// `solver direct;`: a sparse direct solve, CHOLMOD's Cholesky factorisation for symmetric matrices
// and UMFPACK's LU otherwise. The fill-reducing analysis depends on the pattern only and is kept
// between solves; the numerical factorisation is redone for each matrix. The log keeps OpenFOAM's
// line (initial and final residual in OpenFOAM's normalisation, 1 iteration).
#include <cholmod.h>
#include <umfpack.h>

#include <cmath>
#include <memory>

#include "krylov.hpp"
#include "linear_solvers.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

class Cholmod {
public:
    Cholmod() { cholmod_start(&c_); }
    ~Cholmod() {
        if (L_) cholmod_free_factor(&L_, &c_);
        cholmod_finish(&c_);
    }
    Cholmod(const Cholmod&) = delete;
    Cholmod& operator=(const Cholmod&) = delete;

    /// x = A^-1 b for symmetric positive definite A given by its CSR arrays (the upper triangle is read).
    void solve(std::vector<int>& rows, std::vector<int>& cols, std::vector<double>& values, std::span<scalar> x, std::span<double> b,
               bool new_pattern, const std::string& field) {
        cholmod_sparse M{};
        M.nrow = M.ncol = rows.size() - 1;
        M.nzmax = values.size();
        M.p = rows.data();
        M.i = cols.data();
        M.x = values.data();
        M.stype = 1;  // symmetric, upper triangle: CSR row j read as CSC column j
        M.itype = CHOLMOD_INT;
        M.xtype = CHOLMOD_REAL;
        M.dtype = CHOLMOD_DOUBLE;
        M.sorted = 1;
        M.packed = 1;
        if (new_pattern || !L_) {
            if (L_) cholmod_free_factor(&L_, &c_);
            L_ = cholmod_analyze(&M, &c_);
            if (!L_) throw NumericalError("direct solver for " + field + ": CHOLMOD could not analyse the matrix");
        }
        cholmod_factorize(&M, L_, &c_);
        if (c_.status == CHOLMOD_NOT_POSDEF) {
            throw NumericalError("direct solver for " + field +
                                 ": the matrix is symmetric but not definite (CHOLMOD); is a pressure reference missing?");
        }
        cholmod_dense B{};
        B.nrow = b.size();
        B.ncol = 1;
        B.nzmax = b.size();
        B.d = b.size();
        B.x = b.data();
        B.xtype = CHOLMOD_REAL;
        B.dtype = CHOLMOD_DOUBLE;
        cholmod_dense* X = cholmod_solve(CHOLMOD_A, L_, &B, &c_);
        if (!X) throw NumericalError("direct solver for " + field + ": CHOLMOD solve failed");
        const auto* xs = static_cast<const double*>(X->x);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = xs[i];
        cholmod_free_dense(&X, &c_);
    }

private:
    cholmod_common c_{};
    cholmod_factor* L_ = nullptr;
};

class Umfpack {
public:
    ~Umfpack() {
        if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
    }
    Umfpack() = default;
    Umfpack(const Umfpack&) = delete;
    Umfpack& operator=(const Umfpack&) = delete;

    /// x = A^-1 b for A given by its CSR arrays, which UMFPACK reads as the CSC arrays of A^T.
    void solve(const std::vector<int>& rows, const std::vector<int>& cols, const std::vector<double>& values, std::span<scalar> x,
               std::span<const double> b, bool new_pattern, const std::string& field) {
        const int n = static_cast<int>(rows.size()) - 1;
        if (new_pattern || !symbolic_) {
            if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
            if (umfpack_di_symbolic(n, n, rows.data(), cols.data(), values.data(), &symbolic_, nullptr, nullptr) != UMFPACK_OK) {
                throw NumericalError("direct solver for " + field + ": UMFPACK could not analyse the matrix");
            }
        }
        void* numeric = nullptr;
        const int status = umfpack_di_numeric(rows.data(), cols.data(), values.data(), symbolic_, &numeric, nullptr, nullptr);
        if (status != UMFPACK_OK) {
            if (numeric) umfpack_di_free_numeric(&numeric);
            throw NumericalError("direct solver for " + field + ": UMFPACK factorisation failed (" +
                                 (status == UMFPACK_WARNING_singular_matrix ? std::string("singular matrix") : "status " + std::to_string(status)) + ")");
        }
        const int solved = umfpack_di_solve(UMFPACK_At, rows.data(), cols.data(), values.data(), x.data(), b.data(), numeric, nullptr, nullptr);
        umfpack_di_free_numeric(&numeric);
        if (solved != UMFPACK_OK) throw NumericalError("direct solver for " + field + ": UMFPACK solve failed");
    }

private:
    void* symbolic_ = nullptr;
};

class DirectSolver final : public LinearSolver {
public:
    using LinearSolver::LinearSolver;

    SolveReport solve(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b) override {
        const std::size_t n = x.size();
        if ((A.comm().parallel() && A.comm().size() > 1) || A.interfaces()) {
            InputErrorInfo info;
            if (controls_.where) info.pos = controls_.where->value_pos();
            info.message = "the direct solver factorises one process's matrix without coupled patches; it does not run in parallel or "
                           "on cyclic meshes yet";
            info.key_path = "solvers / " + controls_.field;
            info.hint = "choose PCG (DIC) or GAMG for " + controls_.field;
            throw InputError(std::move(info));
        }
        std::vector<scalar> Ax(n), r(n);
        auto [rep, norm] = krylov::start(A, x, b, controls_, "direct", Ax, r);
        if (controls_.min_iter > 0 || !krylov::converged(controls_, rep.initial_residual, rep.final_residual, 0)) {
            const bool new_pattern = pattern_ != A.shared_pattern();
            if (new_pattern) {
                pattern_ = A.shared_pattern();
                rows_.assign(A.pattern().row_offsets().begin(), A.pattern().row_offsets().end());
                cols_.assign(A.pattern().columns().begin(), A.pattern().columns().end());
            }
            values_.assign(A.values().begin(), A.values().end());
            std::vector<double> rhs(b.begin(), b.end());
            const bool symmetric = A.is_symmetric();
            if (!noted_) {
                rep.note = "direct for " + controls_.field + ": " +
                           (symmetric ? "CHOLMOD sparse Cholesky (symmetric matrix)" : "UMFPACK sparse LU (asymmetric matrix)");
                noted_ = true;
            }
            if (symmetric) {
                // Finite-volume Laplacians are negative definite: factorise -A.
                scalar trace = 0;
                for (label i = 0; i < A.n_rows(); ++i) trace += A.diag(i);
                if (trace < 0) {
                    for (auto& v : values_) v = -v;
                    for (auto& v : rhs) v = -v;
                }
                if (!cholmod_) cholmod_ = std::make_unique<Cholmod>();
                cholmod_->solve(rows_, cols_, values_, x, rhs, new_pattern, controls_.field);
            } else {
                if (!umfpack_) umfpack_ = std::make_unique<Umfpack>();
                umfpack_->solve(rows_, cols_, values_, x, rhs, new_pattern, controls_.field);
            }
            krylov::residual(A, x, b, Ax, r);
            rep.final_residual = krylov::sum_mag(A, r) / norm;
            rep.iterations = 1;
        }
        rep.converged = krylov::converged(controls_, rep.initial_residual, rep.final_residual, rep.iterations) || rep.iterations == 1;
        return rep;
    }

private:
    std::shared_ptr<const CsrPattern> pattern_;
    std::vector<int> rows_, cols_;
    std::vector<double> values_;
    std::unique_ptr<Cholmod> cholmod_;
    std::unique_ptr<Umfpack> umfpack_;
    bool noted_ = false;
};

}  // namespace

void register_direct_solver(LinearSolverRegistry& r) {
    r.add("direct", [](const SolverControls& c) -> std::unique_ptr<LinearSolver> { return std::make_unique<DirectSolver>(c); },
          ParamSchema("direct", "sparse direct solve: CHOLMOD (symmetric) or UMFPACK (asymmetric); no OpenFOAM equivalent"));
}

}  // namespace froude
