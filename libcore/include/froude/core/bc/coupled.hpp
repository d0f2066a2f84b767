#pragma once
// Coupled boundaries: patches whose faces are internal faces of the whole problem, with the cell
// on the other side held elsewhere (another process: `processor`; later cyclic and overset). The
// discretisation treats their faces as it treats internal faces, with the other side's values and
// geometry from here:
//     face value   w P + (1 - w) N          value_coeffs:    internal w,    boundary 1 - w
//     face snGrad  dc (N - P)               gradient_coeffs: internal -dc,  boundary dc
// where, unlike other conditions, the boundary coefficients multiply the other side's cell value
// N rather than standing alone (OpenFOAM's coupled form). The weights, delta coefficients and
// non-orthogonal correction vectors are those of an internal face between the two cells.
#include <span>
#include <vector>

#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

template <class T>
class CoupledBoundary : public BoundaryCondition<T> {
public:
    using BoundaryCondition<T>::BoundaryCondition;

    const CoupledBoundary<T>* coupled() const override { return this; }

    /// The cell values across the faces, as of the last evaluate().
    std::span<const T> neighbour_values() const { return neighbour_; }
    /// Owner-side linear weights of the faces.
    std::span<const scalar> weights() const { return weights_; }
    /// 1/|d| (uncorrected schemes) or 1/max(n . d, 0.05 |d|) (non-orthogonal: corrected, limited).
    std::span<const scalar> delta_coeffs(bool non_orthogonal) const { return non_orthogonal ? non_orth_delta_coeffs_ : delta_coeffs_; }
    /// k = n - d / max(n . d, 0.05 |d|)
    std::span<const Vec3> correction_vectors() const { return correction_; }
    /// d = C_N - C_P per face.
    std::span<const Vec3> deltas() const { return deltas_; }

    /// Values of any cell array across the faces (collective: every process calls it for its
    /// coupled patches in patch order).
    virtual std::vector<scalar> across(std::span<const scalar> cells) const = 0;
    virtual std::vector<Vec3> across(std::span<const Vec3> cells) const = 0;
    virtual std::vector<SymmTensor> across(std::span<const SymmTensor> cells) const = 0;
    virtual std::vector<Tensor> across(std::span<const Tensor> cells) const = 0;

    BcCoeffs<T> value_coeffs() const override;
    /// With the non-orthogonal delta coefficients (the corrected schemes').
    BcCoeffs<T> gradient_coeffs() const override { return gradient_coeffs(true); }
    BcCoeffs<T> gradient_coeffs(bool non_orthogonal) const;
    /// dc (N - P) per face, without non-orthogonal correction.
    std::vector<T> sn_grad(std::span<const T> cells, bool non_orthogonal) const;
    /// The same with the non-orthogonal delta coefficients (the cell across, not a boundary value).
    std::vector<T> sn_grad(std::span<const T> cells) const override { return sn_grad(cells, true); }

    void evaluate(std::span<const T> cells, const BcContext& ctx) override;

protected:
    /// Fills the geometry from the other side's cell centres.
    void set_geometry(std::span<const Vec3> neighbour_centres);
    /// Sets the other side's values and the face values from them.
    void set_neighbour(std::span<const T> cells, std::vector<T> neighbour);

private:
    std::vector<T> neighbour_;
    std::vector<scalar> weights_, delta_coeffs_, non_orth_delta_coeffs_;
    std::vector<Vec3> correction_, deltas_;
};

extern template class CoupledBoundary<scalar>;
extern template class CoupledBoundary<Vec3>;
extern template class CoupledBoundary<SymmTensor>;
extern template class CoupledBoundary<Tensor>;

}  // namespace froude
