#pragma once
// Preconditioners and smoothers of OpenFOAM's linear solvers, on CSR matrices whose off-diagonal
// pairs belong to mesh faces (visited in face order, as OpenFOAM's LDU loops visit them):
//   DIC / FDIC  diagonal incomplete Cholesky (symmetric matrices): d_u -= a_lu^2 / d_l
//   DILU        diagonal incomplete LU (asymmetric): d_u -= a_ul a_lu / d_l
//   diagonal    Jacobi: w = r / a_ii
//   none        w = r
// and the GaussSeidel / symGaussSeidel smoothers.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/linear/csr_matrix.hpp"

namespace froude {

class Preconditioner {
public:
    virtual ~Preconditioner() = default;
    /// w = M^-1 r
    virtual void precondition(std::span<const scalar> r, std::span<scalar> w) const = 0;
};

/// The names make_preconditioner accepts.
std::vector<std::string> preconditioner_names();
/// Builds the named preconditioner for A (InputError at `where` for an unknown name).
std::unique_ptr<Preconditioner> make_preconditioner(const std::string& name, const CsrMatrix& A, const Entry* where);

/// `n_sweeps` Gauss-Seidel sweeps on A x = b (forward; symmetric: forward then backward).
void gauss_seidel(const CsrMatrix& A, std::span<scalar> x, std::span<const scalar> b, label n_sweeps, bool symmetric);

}  // namespace froude
