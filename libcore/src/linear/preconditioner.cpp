#include "froude/core/linear/preconditioner.hpp"

#include <algorithm>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// Incomplete factorisation with the sparsity of A restricted to its diagonal: DIC when A is
/// symmetric (upper == lower), DILU otherwise.
class DiagonalIncomplete final : public Preconditioner {
public:
    explicit DiagonalIncomplete(const CsrMatrix& A) : A_(A), rD_(static_cast<std::size_t>(A.n_rows())) {
        const auto& p = A.pattern();
        const auto v = A.values();
        for (label i = 0; i < A.n_rows(); ++i) rD_[static_cast<std::size_t>(i)] = A.diag(i);
        const auto l = p.face_owner(), u = p.face_neighbour(), up = p.face_upper(), lo = p.face_lower();
        for (std::size_t f = 0; f < l.size(); ++f) {
            rD_[static_cast<std::size_t>(u[f])] -=
                v[static_cast<std::size_t>(up[f])] * v[static_cast<std::size_t>(lo[f])] / rD_[static_cast<std::size_t>(l[f])];
        }
        for (auto& d : rD_) d = 1.0 / d;
    }
    void precondition(std::span<const scalar> r, std::span<scalar> w) const override {
        const auto& p = A_.pattern();
        const auto v = A_.values();
        const auto l = p.face_owner(), u = p.face_neighbour(), up = p.face_upper(), lo = p.face_lower();
        const std::size_t n = rD_.size();
        for (std::size_t i = 0; i < n; ++i) w[i] = rD_[i] * r[i];
        // Forward sweep (lower factor), then backward sweep (upper factor), in face order.
        for (std::size_t f = 0; f < l.size(); ++f) {
            const auto uf = static_cast<std::size_t>(u[f]);
            w[uf] -= rD_[uf] * v[static_cast<std::size_t>(lo[f])] * w[static_cast<std::size_t>(l[f])];
        }
        for (std::size_t f = l.size(); f-- > 0;) {
            const auto lf = static_cast<std::size_t>(l[f]);
            w[lf] -= rD_[lf] * v[static_cast<std::size_t>(up[f])] * w[static_cast<std::size_t>(u[f])];
        }
    }

private:
    const CsrMatrix& A_;
    std::vector<scalar> rD_;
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
    const auto ro = A.pattern().row_offsets();
    const auto col = A.pattern().columns();
    const auto v = A.values();
    const auto n = static_cast<std::size_t>(A.n_rows());
    auto relax_row = [&](std::size_t i) {
        scalar s = b[i];
        scalar d = 0;
        for (auto k = static_cast<std::size_t>(ro[i]); k < static_cast<std::size_t>(ro[i + 1]); ++k) {
            const auto j = static_cast<std::size_t>(col[k]);
            if (j == i) d = v[k];
            else s -= v[k] * x[j];
        }
        x[i] = s / d;
    };
    for (label sweep = 0; sweep < n_sweeps; ++sweep) {
        for (std::size_t i = 0; i < n; ++i) relax_row(i);
        if (symmetric)
            for (std::size_t i = n; i-- > 0;) relax_row(i);
    }
}

}  // namespace froude
