#pragma once
// The component grids of an overset mesh: disjoint cell sets of one mesh (OpenFOAM's overset
// layout: meshes merged with mergeMeshes, a `zoneID` cell field numbering them). Zone numbers are
// priorities: where grids overlap, the higher number's cells are solved and the lower's cut out
// (the background is zone 0). Each grid knows its walls (patches of type wall: the bodies that cut
// holes in the others) and its outer boundary (patches of type overset, where it takes its values
// from the grids around it), and how many cell layers each of its cells lies from that boundary.
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude::overset {

inline constexpr label far_from_boundary = std::numeric_limits<label>::max();

class ComponentGrids {
public:
    /// `zone_of_cell`: the zoneID of each cell (whole numbers >= 0). `source` names where they came
    /// from in errors. InputError if an internal face joins two zones (the grids must be disjoint).
    ComponentGrids(const PolyMesh& mesh, std::span<const scalar> zone_of_cell, const std::string& source);

    const PolyMesh& mesh() const { return mesh_; }
    label n_zones() const { return static_cast<label>(cells_.size()); }
    label zone(label cell) const { return zone_[static_cast<std::size_t>(cell)]; }
    std::span<const label> zones() const { return zone_; }
    /// Cells of zone z, ascending.
    std::span<const label> cells(label z) const { return cells_[static_cast<std::size_t>(z)]; }
    /// Wall faces (boundary faces of wall-type patches) owned by zone z's cells.
    std::span<const label> wall_faces(label z) const { return wall_faces_[static_cast<std::size_t>(z)]; }
    /// Faces of zone z's overset patches (its outer boundary), and the mean size (cube root of the
    /// volume; square root of the area in 2-D) of the cells beside them: the fringe's cell size.
    std::span<const label> overset_faces(label z) const { return overset_faces_[static_cast<std::size_t>(z)]; }
    scalar boundary_cell_size(label z) const { return boundary_size_[static_cast<std::size_t>(z)]; }
    /// A cell's size: cube root of its volume, or in 2-D the square root of its volume per depth.
    scalar cell_size(label cell) const;
    /// Cell layers from the zone's overset boundary: 1 for a cell with an overset face, 2 for its
    /// neighbours, ...; far_from_boundary in a zone with no overset patch (a background).
    label layer(label cell) const { return layer_[static_cast<std::size_t>(cell)]; }
    /// Face neighbours of each cell (CSR), within its zone by construction.
    std::span<const label> neighbours(label cell) const {
        return {nbr_.data() + nbr_offsets_[static_cast<std::size_t>(cell)],
                static_cast<std::size_t>(nbr_offsets_[static_cast<std::size_t>(cell) + 1] - nbr_offsets_[static_cast<std::size_t>(cell)])};
    }
    /// True if the mesh is two-dimensional (empty patches): the third direction is not resolved.
    bool two_dimensional() const { return two_d_; }

private:
    const PolyMesh& mesh_;
    std::vector<label> zone_, layer_, nbr_offsets_, nbr_;
    std::vector<std::vector<label>> cells_, wall_faces_, overset_faces_;
    std::vector<scalar> boundary_size_;
    scalar depth_ = 1;  ///< 2-D: the mesh's extent in its empty direction
    bool two_d_ = false;
};

}  // namespace froude::overset
