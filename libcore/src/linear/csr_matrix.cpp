#include "froude/core/linear/csr_matrix.hpp"

#include <algorithm>

#include "froude/core/util/error.hpp"

namespace froude {

CsrPattern::CsrPattern(const PolyMesh& mesh, const CellCoupling* coupling) {
    const auto nc = static_cast<std::size_t>(mesh.n_cells());
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    const std::size_t ni = nei.size();
    // Columns per row: the diagonal, the face neighbours, then (overset) the donors not yet there.
    std::vector<std::vector<label>> extra_columns;
    if (coupling && coupling->n_receptors() > 0) {
        extra_columns.resize(nc);
        for (std::size_t k = 0; k < coupling->n_receptors(); ++k) {
            auto& cols = extra_columns[static_cast<std::size_t>(coupling->receptors[k])];
            for (auto j = coupling->offsets[k]; j < coupling->offsets[k + 1]; ++j) cols.push_back(coupling->donors[static_cast<std::size_t>(j)]);
        }
    }
    std::vector<label> count(nc, 1);  // the diagonal
    for (std::size_t f = 0; f < ni; ++f) {
        ++count[static_cast<std::size_t>(own[f])];
        ++count[static_cast<std::size_t>(nei[f])];
    }
    for (std::size_t c = 0; c < extra_columns.size(); ++c) count[c] += static_cast<label>(extra_columns[c].size());
    row_offsets_.assign(nc + 1, 0);
    for (std::size_t c = 0; c < nc; ++c) row_offsets_[c + 1] = row_offsets_[c] + count[c];
    columns_.assign(static_cast<std::size_t>(row_offsets_[nc]), -1);
    std::vector<label> fill(row_offsets_.begin(), row_offsets_.end() - 1);
    for (std::size_t c = 0; c < nc; ++c) columns_[static_cast<std::size_t>(fill[c]++)] = static_cast<label>(c);
    for (std::size_t f = 0; f < ni; ++f) {
        const auto o = static_cast<std::size_t>(own[f]), n = static_cast<std::size_t>(nei[f]);
        columns_[static_cast<std::size_t>(fill[o]++)] = nei[f];
        columns_[static_cast<std::size_t>(fill[n]++)] = own[f];
    }
    for (std::size_t c = 0; c < extra_columns.size(); ++c) {
        for (const label d : extra_columns[c]) columns_[static_cast<std::size_t>(fill[c]++)] = d;
    }
    // Sort each row and drop repeated columns (a donor that is also a face neighbour).
    std::vector<label> packed_offsets(nc + 1, 0);
    std::size_t out = 0;
    for (std::size_t c = 0; c < nc; ++c) {
        const auto b = columns_.begin() + row_offsets_[c], e = columns_.begin() + row_offsets_[c + 1];
        std::sort(b, e);
        const auto u = std::unique(b, e);
        for (auto it = b; it != u; ++it) columns_[out++] = *it;
        packed_offsets[c + 1] = static_cast<label>(out);
    }
    columns_.resize(out);
    row_offsets_ = std::move(packed_offsets);
    diagonal_.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) diagonal_[c] = position(static_cast<label>(c), static_cast<label>(c));
    face_owner_.assign(own.begin(), own.begin() + static_cast<std::ptrdiff_t>(ni));
    face_neighbour_.assign(nei.begin(), nei.end());
    face_upper_.resize(ni);
    face_lower_.resize(ni);
    for (std::size_t f = 0; f < ni; ++f) {
        face_upper_[f] = position(own[f], nei[f]);
        face_lower_[f] = position(nei[f], own[f]);
    }
    if (!extra_columns.empty()) {
        std::vector<char> known(columns_.size(), 0);
        for (const label k : diagonal_) known[static_cast<std::size_t>(k)] = 1;
        for (std::size_t f = 0; f < ni; ++f) known[static_cast<std::size_t>(face_upper_[f])] = known[static_cast<std::size_t>(face_lower_[f])] = 1;
        for (std::size_t k = 0; k < known.size(); ++k)
            if (!known[k]) extra_.push_back(static_cast<label>(k));
    }
}

label CsrPattern::position(label row, label col) const {
    const auto b = columns_.begin() + row_offsets_[static_cast<std::size_t>(row)];
    const auto e = columns_.begin() + row_offsets_[static_cast<std::size_t>(row) + 1];
    const auto it = std::lower_bound(b, e, col);
    return it != e && *it == col ? static_cast<label>(it - columns_.begin()) : -1;
}

CsrMatrix::CsrMatrix(std::shared_ptr<const CsrPattern> pattern)
    : pattern_(std::move(pattern)), values_(pattern_->n_values(), 0.0) {}

void CsrMatrix::multiply(std::span<const scalar> x, std::span<scalar> y) const {
    FROUDE_ASSERT(x.size() == static_cast<std::size_t>(n_rows()) && y.size() == x.size());
    const auto ro = pattern_->row_offsets();
    const auto col = pattern_->columns();
    const std::size_t n = static_cast<std::size_t>(n_rows());
    for (std::size_t i = 0; i < n; ++i) {
        scalar s = 0;
        for (auto k = static_cast<std::size_t>(ro[i]); k < static_cast<std::size_t>(ro[i + 1]); ++k) {
            s += values_[k] * x[static_cast<std::size_t>(col[k])];
        }
        y[i] = s;
    }
    if (interfaces_) interfaces_->add_multiply(x, y);
}

scalar CsrMatrix::multiply_dot(std::span<const scalar> x, std::span<scalar> y) const {
    FROUDE_ASSERT(x.size() == static_cast<std::size_t>(n_rows()) && y.size() == x.size());
    const label* __restrict ro = pattern_->row_offsets().data();
    const label* __restrict col = pattern_->columns().data();
    const scalar* __restrict v = values_.data();
    const std::size_t n = static_cast<std::size_t>(n_rows());
    scalar dot = 0;
    for (std::size_t i = 0; i < n; ++i) {
        scalar s = 0;
        for (label k = ro[i]; k < ro[i + 1]; ++k) s += v[k] * x[static_cast<std::size_t>(col[k])];
        y[i] = s;
        dot += s * x[i];
    }
    if (interfaces_) dot += interfaces_->add_multiply(x, y);
    return dot;
}

std::vector<scalar> CsrMatrix::row_sums() const {
    const auto ro = pattern_->row_offsets();
    std::vector<scalar> s(static_cast<std::size_t>(n_rows()), 0.0);
    for (std::size_t i = 0; i < s.size(); ++i)
        for (auto k = static_cast<std::size_t>(ro[i]); k < static_cast<std::size_t>(ro[i + 1]); ++k) s[i] += values_[k];
    if (interfaces_) interfaces_->add_row_sums(s);
    return s;
}

bool CsrMatrix::is_symmetric() const {
    const auto up = pattern_->face_upper();
    const auto lo = pattern_->face_lower();
    for (std::size_t f = 0; f < up.size(); ++f)
        if (values_[static_cast<std::size_t>(up[f])] != values_[static_cast<std::size_t>(lo[f])]) return false;
    for (const label k : pattern_->extra())
        if (values_[static_cast<std::size_t>(k)] != 0.0) return false;
    return true;
}

}  // namespace froude
