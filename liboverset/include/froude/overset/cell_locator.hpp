#pragma once
// Which cell of a set (one component grid) contains a point: a uniform grid of bins over the
// set's bounding box, each bin listing the cells whose bounding boxes overlap it (about one cell
// per bin), then an exact test against the candidates' faces (inside every face's plane, with a
// tolerance of 1e-9 of the cell's size: a point on a shared face belongs to either cell). The test
// is exact for convex cells (hexahedra, prisms, tetrahedra, the cells of blockMesh and of
// extruded grids); a point in a dent of a non-convex polyhedron may be missed.
#include <optional>
#include <span>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude::overset {

class CellLocator {
public:
    CellLocator(const PolyMesh& mesh, std::span<const label> cells);

    /// A cell of the set containing x, trying `hint` first when given (last step's donor).
    std::optional<label> locate(const Vec3& x, label hint = -1) const;
    /// Whether cell c contains x (the face-plane test above).
    bool contains(label c, const Vec3& x) const;

private:
    std::size_t bin_index(const std::array<label, 3>& ijk) const;
    std::array<label, 3> bin_of(const Vec3& x) const;

    const PolyMesh& mesh_;
    Vec3 lo_{}, hi_{}, inv_size_{};
    std::array<label, 3> n_{1, 1, 1};
    std::vector<label> bin_offsets_, bin_cells_;
    std::vector<scalar> cell_size_;  ///< per mesh cell (set cells only): cube root of the volume
};

}  // namespace froude::overset
