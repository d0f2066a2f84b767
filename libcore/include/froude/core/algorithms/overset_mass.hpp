#pragma once
// Mass conservation across overset fringes (Froude's correction, switched by OpenFOAM's key
// `oversetAdjustPhi` in the PIMPLE/SIMPLE dictionary). After the pressure equation every
// calculated cell conserves mass, but the receptors' rows are interpolations, not balances: the net
// flux a grid's calculated cells send into the fringe round a hole (the region holding the other
// grids, whose fluid volume is fixed) need not be zero, and that flux is created or lost. Per grid
// with such a fringe the imbalance eps is measured and removed by a potential correction over its
// calculated cells,
//     sum_f a_f (psi_P - psi_N) = - sum_{fringe faces of P} q_f,   q_f = -eps |S_f| / sum |S_f|,
//     a_f = (1/A)_f |S_f| deltaCoeff_f,  psi = 0 on the boundaries where p is fixed
// (the pressure equation's own coefficients, without its non-orthogonal part; a grid with no fixed
// p has one cell pinned instead: p's reference cell, where the pressure equation left the
// imbalance, so that it is removed there), phi += a_f (psi_P - psi_N) and q_f on the fringe faces:
// every calculated cell still conserves, and the fringe's net flux is zero to round-off.
// OpenFOAM v1912's oversetAdjustPhi scales the fringe fluxes of phiHbyA instead, which leaves the
// pressure equation free to undo it.
#include <functional>
#include <span>
#include <vector>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/linear/solver_controls.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude {

struct OversetMassReport {
    std::vector<scalar> imbalance;  ///< per grid: net flux into its hole fringe before the correction (m^3/s)
    bool corrected = false;         ///< a correction was solved
};

/// The correction above on `phi` (absolute fluxes; calculated cells conserving); `gamma_faces` the
/// pressure equation's diffusivity per face (1/A interpolated), `p` for the patches that fix its
/// value, `reference_cell` p's reference cell (-1: none). `record` logs the solve. Nothing to do on an ordinary mesh or when no grid has a hole fringe.
OversetMassReport conserve_overset_mass(const FvContext& fv, std::span<scalar> phi, std::span<const scalar> gamma_faces,
                                        const VolField<scalar>& p, label reference_cell, const SolverControls& controls,
                                        const std::function<void(const SolveReport&)>& record);

}  // namespace froude
