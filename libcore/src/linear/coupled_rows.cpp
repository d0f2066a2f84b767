#include "froude/core/linear/coupled_rows.hpp"

#include <cmath>

#include "froude/core/util/error.hpp"

namespace froude {

CoupledRows::CoupledRows(const CellCoupling& c, CsrMatrix& A, std::span<scalar> b, std::span<const scalar> x) : A_(A) {
    const CsrPattern& p = A.pattern();
    const auto ro = p.row_offsets();
    auto v = A.values();
    auto clear_row = [&](label row) {
        const auto r = static_cast<std::size_t>(row);
        rows_.push_back(row);
        const scalar d = A.diag(row);
        for (auto k = static_cast<std::size_t>(ro[r]); k < static_cast<std::size_t>(ro[r + 1]); ++k) {
            saved_.push_back(v[k]);
            v[k] = 0;
        }
        return d != 0 ? d : 1.0;  // the diagonal's sign too: the rows keep the matrix's definiteness
    };
    for (std::size_t k = 0; k < c.receptors.size(); ++k) {
        const label r = c.receptors[k];
        const scalar scale = clear_row(r);
        A.diag(r) = scale;
        for (auto j = static_cast<std::size_t>(c.offsets[k]); j < static_cast<std::size_t>(c.offsets[k + 1]); ++j) {
            const label pos = p.position(r, c.donors[j]);
            FROUDE_ASSERT(pos >= 0);
            v[static_cast<std::size_t>(pos)] -= scale * c.weights[j];
        }
        b[static_cast<std::size_t>(r)] = 0;
    }
    for (std::size_t i = 0; i < c.types.size(); ++i) {
        if (c.types[i] != CellType::hole) continue;
        const scalar scale = clear_row(static_cast<label>(i));
        A.diag(static_cast<label>(i)) = scale;
        b[i] = scale * x[i];
    }
}

CoupledRows::~CoupledRows() {
    const auto ro = A_.pattern().row_offsets();
    auto v = A_.values();
    std::size_t s = 0;
    for (const label row : rows_) {
        const auto r = static_cast<std::size_t>(row);
        for (auto k = static_cast<std::size_t>(ro[r]); k < static_cast<std::size_t>(ro[r + 1]); ++k) v[k] = saved_[s++];
    }
}

}  // namespace froude
