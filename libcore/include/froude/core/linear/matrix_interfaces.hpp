#pragma once
// The part of a distributed linear system that reaches past this process: for each coupled patch
// (a processor patch) the rows of its faces' cells and one coefficient per face multiplying the
// value of the cell on the other side, so that
//     (A x)_P = sum_j a_Pj x_j + sum_faces of P  c_f x_other(f).
// `other` fetches x across the patch (a halo exchange: collective, every process calls it for the
// same patches in the same order). Preconditioners see only the local block (OpenFOAM's processor
// interfaces are likewise left out of DIC/DILU); matrix products and Gauss-Seidel sweeps see all.
#include <functional>
#include <span>
#include <vector>

#include "froude/core/parallel/communicator.hpp"

namespace froude {

struct MatrixInterface {
    std::vector<label> rows;     ///< the local cell of each face
    std::vector<scalar> coeffs;  ///< per face: the coefficient of the other side's value
    std::function<std::vector<scalar>(std::span<const scalar>)> other;  ///< x of the cells across the faces
};

class MatrixInterfaces {
public:
    explicit MatrixInterfaces(const Communicator& comm) : comm_(&comm) {}

    const Communicator& comm() const { return *comm_; }
    std::vector<MatrixInterface>& patches() { return patches_; }
    const std::vector<MatrixInterface>& patches() const { return patches_; }

    /// y += the interface part of A x; returns that part's contribution to x . y (this process's rows).
    scalar add_multiply(std::span<const scalar> x, std::span<scalar> y) const;
    /// s += the interface coefficients of each row (for OpenFOAM's sumA).
    void add_row_sums(std::span<scalar> s) const;

private:
    const Communicator* comm_;
    std::vector<MatrixInterface> patches_;
};

}  // namespace froude
