#pragma once
// The constraints an overset mesh puts on its cells, as every equation sees them (the narrow
// interface of DESIGN.md: liboverset computes it, libcore applies it, and the flow algorithms
// never include liboverset). Each cell is
//     calculated    its own finite-volume equation,
//     interpolated  a receptor: its row reads  phi_r - sum_i w_i phi_{d_i} = 0  over its donors,
//     hole          inactive (inside a body or covered by a higher-priority grid): phi kept,
// numbered as OpenFOAM's cellTypes field (0, 1, 2). The donors of receptor k are
// donors[offsets[k] .. offsets[k+1]) with the weights at the same positions (summing to 1).
#include <cstdint>
#include <span>
#include <vector>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

enum class CellType : std::uint8_t { calculated = 0, interpolated = 1, hole = 2 };

struct CellCoupling {
    std::vector<CellType> types;  ///< per cell
    std::vector<label> receptors;
    std::vector<label> offsets{0};  ///< per receptor, into donors and weights (size receptors + 1)
    std::vector<label> donors;
    std::vector<scalar> weights;
    std::vector<label> zones;  ///< per cell: its component grid (0 = background)
    /// Per receptor: 1 if it lies in the fringe round a hole (a fringe that encloses other grids,
    /// across which no net flux may pass), 0 if only at its grid's outer boundary.
    std::vector<char> hole_side;
    /// Per cell: 1 where its volume counts once in a sum over the domain (a partition of unity to a
    /// cell: calculated, and its centre not in a calculated cell of a higher-priority grid), so that
    /// totals such as the water volume are not counted twice where grids overlap. Empty: not computed.
    std::vector<char> owned;
    /// Cells live now that were holes at the previous update (a moving grid uncovered them), each
    /// with a donor stencil in the other grids as a receptor has (same layout): their values, and
    /// their old-time levels, are set from it once before the step's equations (fill_uncovered).
    std::vector<label> uncovered;
    std::vector<label> uncovered_offsets{0};
    std::vector<label> uncovered_donors;
    std::vector<scalar> uncovered_weights;

    std::size_t n_receptors() const { return receptors.size(); }
    bool calculated(label cell) const { return types[static_cast<std::size_t>(cell)] == CellType::calculated; }
    /// Whether a face carries flux: one of its cells is calculated (`neighbour` -1 on a boundary face).
    bool carries_flux(label owner, label neighbour) const { return calculated(owner) || (neighbour >= 0 && calculated(neighbour)); }
};

/// Explicit interpolation of the receptors' values from their donors (OpenFOAM's
/// oversetFvMesh::interpolate): passes in receptor order until a receptor whose donors include
/// receptors has settled (at most 20 passes; one when no donor is a receptor).
template <class T>
void interpolate_receptors(const CellCoupling& coupling, std::span<T> values);

/// The uncovered cells' values from their stencils (one pass: their donors are not uncovered cells).
template <class T>
void fill_uncovered(const CellCoupling& coupling, std::span<T> values);
/// The same for a field: its current values and every old-time level (nothing when none is uncovered).
template <class T>
void fill_uncovered_levels(const CellCoupling& coupling, VolField<T>& field);

}  // namespace froude
