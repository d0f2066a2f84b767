#pragma once
// Geometric queries on a set of triangles through a CGAL AABB tree (the meshers' one place for
// them): the nearest point, the first intersection along a segment, all intersections along it.
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

struct TriangleHit {
    Vec3 point;
    label triangle = -1;  ///< index into the triangles given
    scalar t = 0;         ///< along a segment a -> b: point = a + t (b - a); for nearest, the distance
};

class TriangleSearch {
public:
    /// The tree over `triangles` (copied; degenerate ones are left out).
    explicit TriangleSearch(std::span<const std::array<Vec3, 3>> triangles);
    ~TriangleSearch();
    TriangleSearch(TriangleSearch&&) noexcept;
    TriangleSearch& operator=(TriangleSearch&&) noexcept;

    bool empty() const;
    /// The nearest point of the triangles to `x` (t = its distance); nullopt if there are none.
    std::optional<TriangleHit> nearest(const Vec3& x) const;
    /// The intersection of the segment a -> b nearest to a, if any.
    std::optional<TriangleHit> first_hit(const Vec3& a, const Vec3& b) const;
    /// Every intersection of the segment a -> b, by increasing t (one per crossing: triangles met
    /// at the same point, through a shared edge or corner, count once).
    std::vector<TriangleHit> all_hits(const Vec3& a, const Vec3& b) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Nearest points on a set of line segments (feature edges) through a CGAL AABB tree.
class SegmentSearch {
public:
    explicit SegmentSearch(std::span<const std::array<Vec3, 2>> segments);
    ~SegmentSearch();
    SegmentSearch(SegmentSearch&&) noexcept;
    SegmentSearch& operator=(SegmentSearch&&) noexcept;
    bool empty() const;
    /// The nearest point of the segments to `x` (`triangle` is the segment's index, t its distance).
    std::optional<TriangleHit> nearest(const Vec3& x) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace froude
