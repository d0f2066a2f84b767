#pragma once
// Sparse matrices of finite-volume equations in CSR (row-major) form. The sparsity pattern comes
// from the mesh once per topology (row = cell; columns = the cell and its face neighbours, sorted)
// and is shared by every equation on that mesh; each internal face knows where its two
// off-diagonal coefficients sit (a_own,nei in the owner's row, a_nei,own in the neighbour's).
#include <memory>
#include <span>
#include <vector>

#include "froude/core/linear/cell_coupling.hpp"
#include "froude/core/linear/matrix_interfaces.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

class CsrPattern {
public:
    /// With an overset `coupling`, each receptor's row also holds its donors' columns (zero in
    /// every assembled equation until the coupling's rows are put in, FvMatrix::solve).
    explicit CsrPattern(const PolyMesh& mesh, const CellCoupling* coupling = nullptr);

    label n_rows() const { return static_cast<label>(row_offsets_.size()) - 1; }
    std::span<const label> row_offsets() const { return row_offsets_; }
    std::span<const label> columns() const { return columns_; }
    /// Position of a_ii in the value array, per row.
    std::span<const label> diagonal() const { return diagonal_; }
    /// Positions of a_own,nei (upper) and a_nei,own (lower) per internal face.
    std::span<const label> face_upper() const { return face_upper_; }
    std::span<const label> face_lower() const { return face_lower_; }
    /// Lower (owner) and upper (neighbour) row of each internal face, in the mesh's face order.
    std::span<const label> face_owner() const { return face_owner_; }
    std::span<const label> face_neighbour() const { return face_neighbour_; }
    std::size_t n_values() const { return columns_.size(); }
    /// Position of a_row,col, or -1 if the pattern has no such entry.
    label position(label row, label col) const;
    /// Positions of the entries that are neither diagonal nor a face pair (overset donors).
    std::span<const label> extra() const { return extra_; }

private:
    std::vector<label> row_offsets_, columns_, diagonal_, face_upper_, face_lower_, face_owner_, face_neighbour_, extra_;
};

/// A square CSR matrix on a shared pattern: this process's rows of the system, and (in a parallel
/// run) the interfaces coupling them to other processes' rows. The products below include the
/// interfaces; `comm()` is what solvers reduce their norms and scalar products over.
class CsrMatrix {
public:
    explicit CsrMatrix(std::shared_ptr<const CsrPattern> pattern);

    const CsrPattern& pattern() const { return *pattern_; }
    std::shared_ptr<const CsrPattern> shared_pattern() const { return pattern_; }
    label n_rows() const { return pattern_->n_rows(); }
    std::span<scalar> values() { return values_; }
    std::span<const scalar> values() const { return values_; }
    scalar& diag(label i) { return values_[static_cast<std::size_t>(pattern_->diagonal()[static_cast<std::size_t>(i)])]; }
    scalar diag(label i) const { return values_[static_cast<std::size_t>(pattern_->diagonal()[static_cast<std::size_t>(i)])]; }

    /// Couples the rows to other processes (kept by reference: `interfaces` must outlive its use
    /// here; null for none). Without interfaces the matrix is serial (comm() is self()).
    void set_interfaces(const MatrixInterfaces* interfaces) { interfaces_ = interfaces; }
    const MatrixInterfaces* interfaces() const { return interfaces_; }
    const Communicator& comm() const { return interfaces_ ? interfaces_->comm() : Communicator::self(); }

    /// y = A x
    void multiply(std::span<const scalar> x, std::span<scalar> y) const;
    /// y = A x, returning x . y over this process's rows (one pass over memory, as CG needs both).
    scalar multiply_dot(std::span<const scalar> x, std::span<scalar> y) const;
    /// Row sums of A (OpenFOAM's sumA).
    std::vector<scalar> row_sums() const;
    /// True if a_ij == a_ji for every face pair (exactly) and every other off-diagonal entry is zero.
    bool is_symmetric() const;

private:
    std::shared_ptr<const CsrPattern> pattern_;
    std::vector<scalar> values_;
    const MatrixInterfaces* interfaces_ = nullptr;
};

}  // namespace froude
