#include "froude/core/linear/preconditioner.hpp"

#include <algorithm>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// Incomplete factorisation with the sparsity of A restricted to its diagonal: DIC when A is
/// symmetric (upper == lower), DILU otherwise. The products rD_u a_lu and rD_l a_ul are kept per
/// face in face order (OpenFOAM's FDIC arrangement: the same arithmetic as DIC, evaluated left to
/// right as OpenFOAM does, with contiguous memory access).
class DiagonalIncomplete final : public Preconditioner {
public:
    explicit DiagonalIncomplete(const CsrMatrix& A) : rD_(static_cast<std::size_t>(A.n_rows())) {
        const auto& p = A.pattern();
        const auto v = A.values();
        for (label i = 0; i < A.n_rows(); ++i) rD_[static_cast<std::size_t>(i)] = A.diag(i);
        const auto l = p.face_owner(), u = p.face_neighbour(), up = p.face_upper(), lo = p.face_lower();
        const std::size_t nf = l.size();
        for (std::size_t f = 0; f < nf; ++f) {
            rD_[static_cast<std::size_t>(u[f])] -=
                v[static_cast<std::size_t>(up[f])] * v[static_cast<std::size_t>(lo[f])] / rD_[static_cast<std::size_t>(l[f])];
        }
        for (auto& d : rD_) d = 1.0 / d;
        l_.assign(l.begin(), l.end());
        u_.assign(u.begin(), u.end());
        rDu_lower_.resize(nf);
        rDl_upper_.resize(nf);
        for (std::size_t f = 0; f < nf; ++f) {
            rDu_lower_[f] = rD_[static_cast<std::size_t>(u[f])] * v[static_cast<std::size_t>(lo[f])];
            rDl_upper_[f] = rD_[static_cast<std::size_t>(l[f])] * v[static_cast<std::size_t>(up[f])];
        }
    }
    void precondition(std::span<const scalar> r, std::span<scalar> w) const override {
        const std::size_t n = rD_.size(), nf = l_.size();
        const label* __restrict l = l_.data();
        const label* __restrict u = u_.data();
        const scalar* __restrict lower = rDu_lower_.data();
        const scalar* __restrict upper = rDl_upper_.data();
        scalar* __restrict wp = w.data();
        for (std::size_t i = 0; i < n; ++i) wp[i] = rD_[i] * r[i];
        // Forward sweep (lower factor), then backward sweep (upper factor), in face order.
        for (std::size_t f = 0; f < nf; ++f) wp[u[f]] -= lower[f] * wp[l[f]];
        for (std::size_t f = nf; f-- > 0;) wp[l[f]] -= upper[f] * wp[u[f]];
    }

private:
    std::vector<scalar> rD_;
    std::vector<label> l_, u_;
    std::vector<scalar> rDu_lower_, rDl_upper_;
};

class Diagonal final : public Preconditioner {
public:
    explicit Diagonal(const CsrMatrix& A) : rD_(static_cast<std::size_t>(A.n_rows())) {
        for (label i = 0; i < A.n_rows(); ++i) rD_[static_cast<std::size_t>(i)] = 1.0 / A.diag(i);
    }
    void precondition(std::span<const scalar> r, std::span<scalar> w) const override {
        for (std::size_t i = 0; i < rD_.size(); ++i) w[i] = rD_[i] * r[i];
    }

private:
    std::vector<scalar> rD_;
};

class NoPreconditioner final : public Preconditioner {
public:
    void precondition(std::span<const scalar> r, std::span<scalar> w) const override { std::copy(r.begin(), r.end(), w.begin()); }
};

}  // namespace

std::vector<std::string> preconditioner_names() { return {"DIC", "DILU", "FDIC", "diagonal", "none"}; }

std::unique_ptr<Preconditioner> make_preconditioner(const std::string& name, const CsrMatrix& A, const Entry* where) {
    if (name == "DIC" || name == "FDIC" || name == "DILU") {
        // FDIC is OpenFOAM's faster arrangement of DIC: the same factors.
        if ((name != "DILU") && !A.is_symmetric()) {
            throw NumericalError(name + " preconditioner needs a symmetric matrix; use DILU (with PBiCGStab) for this one");
        }
        return std::make_unique<DiagonalIncomplete>(A);
    }
    if (name == "diagonal") return std::make_unique<Diagonal>(A);
    if (name == "none") return std::make_unique<NoPreconditioner>();
    InputErrorInfo info;
    if (where) {
        info.pos = where->value_pos();
        info.key_path = where->key_path();
    }
    info.message = "unknown preconditioner '" + name + "'";
    info.choices = preconditioner_names();
    const std::string guess = did_you_mean(name, info.choices);
    if (!guess.empty()) info.hint = "did you mean '" + guess + "'?";
    throw InputError(std::move(info));
}

void gauss_seidel(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b, label n_sweeps, bool symmetric) {
    const label* __restrict ro = A.pattern().row_offsets().data();
    const label* __restrict col = A.pattern().columns().data();
    const label* __restrict diag = A.pattern().diagonal().data();
    const scalar* __restrict v = A.values().data();
    scalar* __restrict xp = x.data();
    const auto n = static_cast<std::size_t>(A.n_rows());
    // Each row's update waits for the previous row's: multiplying by the reciprocal diagonal
    // instead of dividing shortens that chain several-fold (the result differs only by rounding).
    std::vector<scalar> rD(n);
    for (std::size_t i = 0; i < n; ++i) rD[i] = 1.0 / v[diag[i]];
    // Across processor interfaces the other side's values are those at the start of the sweep
    // (OpenFOAM's Gauss-Seidel does the same): they move to the right-hand side.
    const MatrixInterfaces* interfaces = A.interfaces();
    std::vector<scalar> b_local;
    const scalar* __restrict bp = b.data();
    // Columns are sorted, so the diagonal splits each row into its lower and upper part.
    auto relax_row = [&](std::size_t i) {
        scalar s = bp[i];
        const label d = diag[i];
        for (label k = ro[i]; k < d; ++k) s -= v[k] * xp[col[k]];
        for (label k = d + 1; k < ro[i + 1]; ++k) s -= v[k] * xp[col[k]];
        xp[i] = s * rD[i];
    };
    for (label sweep = 0; sweep < n_sweeps; ++sweep) {
        if (interfaces) {
            b_local.assign(n, 0.0);
            interfaces->add_multiply(x, b_local);
            for (std::size_t i = 0; i < n; ++i) b_local[i] = b[i] - b_local[i];
            bp = b_local.data();
        }
        for (std::size_t i = 0; i < n; ++i) relax_row(i);
        if (symmetric)
            for (std::size_t i = n; i-- > 0;) relax_row(i);
    }
}

}  // namespace froude
