#include "froude/core/mesh/triangle_distance.hpp"

#include <cmath>
#include <limits>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

namespace froude {

namespace {
// Distances need no exact predicates: the plain double kernel is CGAL's fastest for AABB queries.
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point point(const Vec3& v) { return {v[0], v[1], v[2]}; }
}  // namespace

struct TriangleDistance::Impl {
    std::vector<Triangle> triangles;
    Tree tree;
};

TriangleDistance::TriangleDistance(std::span<const std::array<Vec3, 3>> triangles) : impl_(std::make_unique<Impl>()) {
    impl_->triangles.reserve(triangles.size());
    for (const auto& t : triangles) {
        const Triangle tri(point(t[0]), point(t[1]), point(t[2]));
        if (!tri.is_degenerate()) impl_->triangles.push_back(tri);
    }
    if (impl_->triangles.empty()) return;
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.accelerate_distance_queries();
}

TriangleDistance::~TriangleDistance() = default;
TriangleDistance::TriangleDistance(TriangleDistance&&) noexcept = default;
TriangleDistance& TriangleDistance::operator=(TriangleDistance&&) noexcept = default;

std::vector<scalar> TriangleDistance::distances(std::span<const Vec3> points) const {
    std::vector<scalar> d(points.size(), std::numeric_limits<scalar>::infinity());
    if (impl_->triangles.empty()) return d;
    for (std::size_t i = 0; i < points.size(); ++i) d[i] = std::sqrt(impl_->tree.squared_distance(point(points[i])));
    return d;
}

scalar point_face_distance(const Vec3& p, std::span<const Vec3> face) {
    const Point q = point(p);
    if (face.size() == 3) return std::sqrt(CGAL::squared_distance(q, Triangle(point(face[0]), point(face[1]), point(face[2]))));
    Vec3 c{};
    for (const Vec3& v : face) c += v;
    c /= static_cast<scalar>(face.size());
    scalar d2 = std::numeric_limits<scalar>::infinity();
    for (std::size_t i = 0; i < face.size(); ++i) {
        const Triangle t(point(face[i]), point(face[(i + 1) % face.size()]), point(c));
        if (!t.is_degenerate()) d2 = std::min(d2, CGAL::squared_distance(q, t));
    }
    return std::sqrt(d2);
}

}  // namespace froude
