#pragma once
// The discretised equation of one field (OpenFOAM's fvMatrix): scalar coefficients on the shared
// CSR pattern, a source per cell, and per boundary face the two coefficients of OpenFOAM's form
//     diagonal += internal_coeffs   (multiplies the owner cell's value)
//     source   += boundary_coeffs
// so that the equation reads  A psi = source. On coupled (processor) patches the boundary
// coefficients multiply the cell across the face instead (OpenFOAM's coupled form): solve() hands
// them to the linear solver as matrix interfaces; H() and flux() take those cells' values from the
// patch. The coefficients are scalars even for a vector field (one matrix, solved component by
// component); boundary coefficients are per component.
// fvm:: operators return FvMatrix by value and combine with +, -, == (a field per unit volume
// on the right). Holds its field and discretisation by reference: both must outlive it.
#include <string>
#include <vector>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/linear/solver_controls.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude {

template <class T>
class FvMatrix {
public:
    FvMatrix(const FvContext& fv, VolField<T>& psi);
    FvMatrix(FvMatrix&&) noexcept = default;
    FvMatrix& operator=(FvMatrix&&) noexcept = default;
    FvMatrix(const FvMatrix&) = delete;
    FvMatrix& operator=(const FvMatrix&) = delete;

    const FvContext& fv() const { return *fv_; }
    VolField<T>& psi() const { return *psi_; }
    CsrMatrix& matrix() { return A_; }
    const CsrMatrix& matrix() const { return A_; }
    std::vector<T>& source() { return source_; }
    const std::vector<T>& source() const { return source_; }
    std::vector<std::vector<T>>& internal_coeffs() { return internal_; }
    std::vector<std::vector<T>>& boundary_coeffs() { return boundary_; }
    const std::vector<std::vector<T>>& internal_coeffs() const { return internal_; }
    const std::vector<std::vector<T>>& boundary_coeffs() const { return boundary_; }

    FvMatrix& operator+=(const FvMatrix& o);
    FvMatrix& operator-=(const FvMatrix& o);
    FvMatrix& operator*=(scalar s);
    FvMatrix& negate() { return *this *= -1.0; }
    /// Adds an explicit source term s (per unit volume) to the left-hand side: A psi + s = ...
    FvMatrix& add_source(std::span<const T> s);

    /// Implicit under-relaxation (OpenFOAM's fvMatrix::relax): the diagonal is made at least
    /// diagonally dominant, divided by alpha, and the source compensated with the current psi.
    void relax(scalar alpha);
    /// Fixes psi in `cell` to `value` when the field's level is otherwise unset (scalar only).
    void set_reference(label cell, scalar value);
    /// Fixes psi in each of `cells` to its value in `values` (OpenFOAM's setValues; the near-wall
    /// cells of epsilon and omega wall functions): psi is set, the row reduces to its diagonal, and
    /// the coupling of neighbouring rows to the cell moves to their sources. Scalar, serial faces
    /// only (a coupled patch face of such a cell loses its coefficients, as in OpenFOAM).
    void set_values(std::span<const label> cells, std::span<const T> values);

    /// Solves component by component (directions not solved in 2-D skipped); psi is updated and its
    /// boundary re-evaluated. One report per solved component.
    std::vector<SolveReport> solve(const SolverControls& controls, const BcContext& ctx = {});

    /// OpenFOAM's A(): the diagonal (with the component average of the boundary part) per volume.
    std::vector<scalar> A() const;
    /// OpenFOAM's H(): (source - off-diagonal part applied to psi) per volume.
    std::vector<T> H() const;
    /// OpenFOAM's H1(): minus the off-diagonal row sum per volume (SIMPLEC's neighbour sum; on
    /// coupled patches the component average of the coefficient across counts as off-diagonal).
    std::vector<scalar> H1() const;
    /// The face flux of the equation's operator applied to psi (OpenFOAM's fvMatrix::flux), on all
    /// faces; for a pressure equation this is the pressure-gradient part of the face flux.
    std::vector<T> flux() const;
    /// Keeps the explicit correction flux of a laplacian (internal faces), added by flux().
    void set_face_flux_correction(std::vector<T> c) { face_flux_correction_ = std::move(c); }
    /// True if no boundary condition fixes the field's level (a pure-Neumann problem), on any process.
    bool needs_reference() const;

private:
    const FvContext* fv_;
    VolField<T>* psi_;
    CsrMatrix A_;
    std::vector<T> source_;
    std::vector<std::vector<T>> internal_, boundary_;
    std::vector<T> face_flux_correction_;  ///< explicit non-orthogonal correction flux (internal faces, or all with coupled patches), if any
};

template <class T>
FvMatrix<T> operator+(FvMatrix<T> a, const FvMatrix<T>& b) { return std::move(a += b); }
template <class T>
FvMatrix<T> operator-(FvMatrix<T> a, const FvMatrix<T>& b) { return std::move(a -= b); }
template <class T>
FvMatrix<T> operator-(FvMatrix<T> a) { return std::move(a.negate()); }
/// `A == s`: the equation A psi = s with s per unit volume (OpenFOAM's operator==).
template <class T>
FvMatrix<T> operator==(FvMatrix<T> a, std::span<const T> s) {
    std::vector<T> neg(s.begin(), s.end());
    for (auto& v : neg) v = -v;
    return std::move(a.add_source(neg));
}
template <class T>
FvMatrix<T> operator==(FvMatrix<T> a, const std::vector<T>& s) { return std::move(a) == std::span<const T>(s); }
/// `A == B`: A - B.
template <class T>
FvMatrix<T> operator==(FvMatrix<T> a, const FvMatrix<T>& b) { return std::move(a -= b); }

extern template class FvMatrix<scalar>;
extern template class FvMatrix<Vec3>;

}  // namespace froude
