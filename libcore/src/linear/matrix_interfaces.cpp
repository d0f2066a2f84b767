#include "froude/core/linear/matrix_interfaces.hpp"

namespace froude {

void MatrixInterfaces::add_multiply(std::span<const scalar> x, std::span<scalar> y) const {
    for (const MatrixInterface& p : patches_) {
        const std::vector<scalar> xo = p.other(x);
        for (std::size_t f = 0; f < p.rows.size(); ++f) y[static_cast<std::size_t>(p.rows[f])] += p.coeffs[f] * xo[f];
    }
}

void MatrixInterfaces::add_row_sums(std::span<scalar> s) const {
    for (const MatrixInterface& p : patches_)
        for (std::size_t f = 0; f < p.rows.size(); ++f) s[static_cast<std::size_t>(p.rows[f])] += p.coeffs[f];
}

}  // namespace froude
