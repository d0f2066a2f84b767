#pragma once
// Which side of a closed triangulated surface a point lies on (inside the bounded region it
// encloses, outside, or on it), robustly, with CGAL's Side_of_triangle_mesh over an AABB tree.
// The surface's triangles need not be consistently oriented; it must be closed (every edge shared
// by two triangles) and not self-intersecting.
#include <memory>
#include <string>

#include "froude/core/mesh/tri_surface.hpp"

namespace froude {

enum class Side { inside, outside, on };

class SurfaceSide {
public:
    /// Throws InputError naming `what` (the file) if the surface is not closed.
    SurfaceSide(const TriSurface& surface, const std::string& what);
    ~SurfaceSide();
    SurfaceSide(const SurfaceSide&) = delete;
    SurfaceSide& operator=(const SurfaceSide&) = delete;

    Side side(const Vec3& x) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace froude
