#pragma once
// The overset rows of one linear solve (DESIGN.md: receptor rows phi_r - sum_i w_i phi_{d_i} = 0
// in the shared CSR matrix). Construction puts them into A and b, destruction restores A's rows,
// so that an equation's A(), H() and flux() keep their finite-volume meaning after the solve.
// Receptor rows are scaled by the row's diagonal, sign included (the system keeps its scale and the
// sign pattern of its rows, which Krylov and AMG solvers need, and OpenFOAM's residual
// normalisation weighs them as the rows they replace); hole rows keep the cell's value.
#include <span>
#include <vector>

#include "froude/core/linear/csr_matrix.hpp"

namespace froude {

class CoupledRows {
public:
    /// `A` must be on a pattern built with `coupling` (its receptors' rows hold their donors).
    CoupledRows(const CellCoupling& coupling, CsrMatrix& A, std::span<scalar> b, std::span<const scalar> x);
    ~CoupledRows();
    CoupledRows(const CoupledRows&) = delete;
    CoupledRows& operator=(const CoupledRows&) = delete;

private:
    CsrMatrix& A_;
    std::vector<label> rows_;
    std::vector<scalar> saved_;  ///< the rows' values, concatenated in rows_ order
};

}  // namespace froude
