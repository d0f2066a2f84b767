#pragma once
// Cell selections by region, as OpenFOAM's topoSet cell sources (used by setFields): a cell is
// selected when its centre lies in the region.
//   boxToCell       box (min) (max);  or  boxes ((min) (max) (min) (max) ...);
//   cylinderToCell  p1 (x y z); p2 (x y z); radius r;   (the finite cylinder on the axis p1-p2)
//   sphereToCell    centre (x y z); radius r;
//   surfaceToCell   file "constant/triSurface/x.stl"; outsidePoints ((x y z)); includeInside yes;
//                   includeOutside no; includeCut no;   (cells by their points' side of a closed
//                   surface: inside when all points are inside, cut when they are on both sides)
//   regionToCell    insidePoints ((x y z) ...);   (the connected parts of the mesh, through its
//                   internal faces, holding the cells nearest the points: a component grid)
//   zoneToCell      zone name;  or  zones (a b);   (the cells of cellZones, e.g. blockMesh's)
// Registered by name like every other model; an unknown source lists the known ones.
#include <memory>
#include <vector>

#include "froude/core/mesh/cell_clipping.hpp"
#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

class CellSource {
public:
    virtual ~CellSource() = default;
    /// True if the point lies in the region (boundary included).
    virtual bool contains(const Vec3& x) const = 0;
    /// The cells of `mesh` whose centres lie in the region, in increasing order.
    virtual std::vector<label> select(const PolyMesh& mesh) const;
    /// The region as half-spaces when it is one convex polyhedron (a single box), else empty.
    virtual std::vector<HalfSpace> half_spaces() const { return {}; }
    /// Per cell, the fraction of its volume inside the region (exact for planar-faced cells);
    /// the region must be convex (half_spaces() not empty).
    std::vector<scalar> volume_fractions(const PolyMesh& mesh) const;
};

/// Factory argument: the source's dictionary (`boxToCell { box (0 0 0) (1 1 1); }`).
using CellSourceRegistry = Registry<CellSource, const Dict&>;

/// Registers boxToCell, cylinderToCell, sphereToCell, surfaceToCell, regionToCell, zoneToCell.
void register_cell_sources(CellSourceRegistry& r);

}  // namespace froude
