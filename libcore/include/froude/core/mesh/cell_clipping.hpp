#pragma once
// The part of a cell inside a convex region given by half-spaces {x : n . x <= d}: the cell is cut
// into tetrahedra (cell centre, face centre, one edge of the face), and each is clipped plane by
// plane, a tetrahedron cut by a plane splitting into at most three. Exact for cells whose faces
// are planar (the tetrahedra then fill the cell exactly); used for the volume fractions of cells
// cut by a setFields region (a free surface at rest starts exactly level).
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct HalfSpace {
    Vec3 normal;   ///< outward normal (need not be unit)
    scalar offset;  ///< the region is normal . x <= offset
};

/// Volume of cell `cell` inside all the half-spaces.
scalar clipped_volume(const PolyMesh& mesh, label cell, const std::vector<HalfSpace>& region);
/// Volume of cell `cell` on the inner side of one plane (the same decomposition, nothing allocated:
/// for the many calls of a plane reconstruction).
scalar clipped_volume(const PolyMesh& mesh, label cell, const HalfSpace& half);

}  // namespace froude
