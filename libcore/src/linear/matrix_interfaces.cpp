#include "froude/core/linear/matrix_interfaces.hpp"

namespace froude {

scalar MatrixInterfaces::add_multiply(std::span<const scalar> x, std::span<scalar> y) const {
    scalar dot = 0;
    for (const MatrixInterface& p : patches_) {
        const std::vector<scalar> xo = p.other(x);
        for (std::size_t f = 0; f < p.rows.size(); ++f) {
            const auto row = static_cast<std::size_t>(p.rows[f]);
            const scalar v = p.coeffs[f] * xo[f];
            y[row] += v;
            dot += v * x[row];
        }
    }
    return dot;
}

void MatrixInterfaces::add_row_sums(std::span<scalar> s) const {
    for (const MatrixInterface& p : patches_)
        for (std::size_t f = 0; f < p.rows.size(); ++f) s[static_cast<std::size_t>(p.rows[f])] += p.coeffs[f];
}

}  // namespace froude
