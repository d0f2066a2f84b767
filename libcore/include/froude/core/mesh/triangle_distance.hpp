#pragma once
// Exact distance from points to a set of triangles (a wall surface): a CGAL AABB tree over the
// triangles, queried for the closest point. Used for the wall distance of turbulence models.
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

class TriangleDistance {
public:
    /// The tree over `triangles` (copied); an empty set gives infinite distances.
    explicit TriangleDistance(std::span<const std::array<Vec3, 3>> triangles);
    ~TriangleDistance();
    TriangleDistance(TriangleDistance&&) noexcept;
    TriangleDistance& operator=(TriangleDistance&&) noexcept;

    /// Distance from each point to the nearest triangle.
    std::vector<scalar> distances(std::span<const Vec3> points) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Distance from `p` to the polygon `face` (points in order): the nearest of the triangles about
/// the polygon's point average, as OpenFOAM's face::nearestPoint.
scalar point_face_distance(const Vec3& p, std::span<const Vec3> face);

}  // namespace froude
