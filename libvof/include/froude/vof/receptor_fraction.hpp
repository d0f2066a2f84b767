#pragma once
// Overset meshes: the phase fraction of a receptor from the interface its donors hold, rather than
// from a weighted mean of their fractions. A mean of cell fractions across non-matching grids is not
// the fraction of the receptor's own cell under the same interface (a level free surface gives each
// grid's cells exact plane-cut fractions, and their mean is another number), and the mismatch drives
// a circulation through the fringe that creates or destroys water. Where the stencil holds the
// interface (donor fractions not all 0 or all 1), a plane is fitted to it:
//   normal   from the least-squares gradient of alpha over the donors' centres;
//   position so that the plane cuts from the donor cells the water they hold (sum V_i alpha_i);
// and the receptor takes the fraction of its own cell on the water side of that plane (exact for a
// level interface that Cartesian donors hold as exact fractions; close for others, whose gradient
// tilts the normal), kept within the donors' range of fractions as the weighted mean is. Elsewhere the weighted mean, in [0, 1]. It is not
// conservative either, but the mismatch, and with it the water created or lost, is far smaller
// (docs/VALIDATION.md, "Overset grids in vof").
#include <span>

#include "froude/core/linear/cell_coupling.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

/// Sets alpha at every receptor of `coupling` from its donors as above (donors' values as given).
void reconstruct_receptor_fractions(const PolyMesh& mesh, const CellCoupling& coupling, std::span<scalar> alpha);

}  // namespace froude
