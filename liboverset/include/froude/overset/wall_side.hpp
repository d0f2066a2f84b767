#pragma once
// Signed distance from points to a set of wall faces: positive on the solid side (where the
// faces' area vectors point: out of the fluid), negative in the fluid. The sign is that of the
// angle-weighted pseudo-normal at the nearest point (Baerentzen and Aanaes 2005: exact for closed
// surfaces, and right on either side of an open one near it), with a CGAL AABB tree for the
// nearest point. Faces are split into triangles about their centres, as OpenFOAM does.
#include <memory>
#include <span>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude::overset {

class WallSide {
public:
    WallSide(const PolyMesh& mesh, std::span<const label> wall_faces);
    ~WallSide();
    WallSide(const WallSide&) = delete;
    WallSide& operator=(const WallSide&) = delete;

    /// Signed distance (positive inside the solid); -infinity for an empty set (no solid anywhere).
    scalar signed_distance(const Vec3& x) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace froude::overset
