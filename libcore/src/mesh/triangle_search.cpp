#include "froude/core/mesh/triangle_search.hpp"

#include <algorithm>
#include <cmath>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

namespace froude {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Segment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point point(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 vec(const Point& p) { return {p.x(), p.y(), p.z()}; }
}  // namespace

struct TriangleSearch::Impl {
    std::vector<Triangle> triangles;
    std::vector<label> index;  // tree triangle -> caller's triangle
    Tree tree;
    label id(Iterator it) const { return index[static_cast<std::size_t>(it - triangles.cbegin())]; }
};

TriangleSearch::TriangleSearch(std::span<const std::array<Vec3, 3>> triangles) : impl_(std::make_unique<Impl>()) {
    impl_->triangles.reserve(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        const Triangle tri(point(t[0]), point(t[1]), point(t[2]));
        if (tri.is_degenerate()) continue;
        impl_->triangles.push_back(tri);
        impl_->index.push_back(static_cast<label>(i));
    }
    if (impl_->triangles.empty()) return;
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.build();
    impl_->tree.accelerate_distance_queries();
}

TriangleSearch::~TriangleSearch() = default;
TriangleSearch::TriangleSearch(TriangleSearch&&) noexcept = default;
TriangleSearch& TriangleSearch::operator=(TriangleSearch&&) noexcept = default;

bool TriangleSearch::empty() const { return impl_->triangles.empty(); }

std::optional<TriangleHit> TriangleSearch::nearest(const Vec3& x) const {
    if (empty()) return std::nullopt;
    const auto [p, it] = impl_->tree.closest_point_and_primitive(point(x));
    const Vec3 q = vec(p);
    return TriangleHit{q, impl_->id(it), mag(q - x)};
}

std::vector<TriangleHit> TriangleSearch::all_hits(const Vec3& a, const Vec3& b) const {
    std::vector<TriangleHit> hits;
    if (empty()) return hits;
    const Segment s(point(a), point(b));
    if (s.is_degenerate()) return hits;
    using Intersection = Tree::Intersection_and_primitive_id<Segment>::Type;
    std::vector<Intersection> found;
    impl_->tree.all_intersections(s, std::back_inserter(found));
    const Vec3 d = b - a;
    const scalar L2 = dot(d, d);
    for (const auto& [what, it] : found) {
        Vec3 x;
        if (const Point* p = boost::get<Point>(&what)) x = vec(*p);
        else if (const Segment* seg = boost::get<Segment>(&what)) x = vec(CGAL::squared_distance(point(a), seg->source()) < CGAL::squared_distance(point(a), seg->target()) ? seg->source() : seg->target());
        else continue;
        hits.push_back({x, impl_->id(it), dot(x - a, d) / L2});
    }
    std::sort(hits.begin(), hits.end(), [](const TriangleHit& p, const TriangleHit& q) { return p.t < q.t; });
    // A segment through an edge or a corner meets each triangle there: one crossing.
    hits.erase(std::unique(hits.begin(), hits.end(), [](const TriangleHit& p, const TriangleHit& q) { return q.t - p.t < 1e-12; }), hits.end());
    return hits;
}

std::optional<TriangleHit> TriangleSearch::first_hit(const Vec3& a, const Vec3& b) const {
    if (empty()) return std::nullopt;
    const Segment s(point(a), point(b));
    if (s.is_degenerate() || !impl_->tree.do_intersect(s)) return std::nullopt;
    const auto hits = all_hits(a, b);
    if (hits.empty()) return std::nullopt;
    return hits.front();
}

namespace {
using SegmentIterator = std::vector<Segment>::const_iterator;
using SegmentPrimitive = CGAL::AABB_segment_primitive<Kernel, SegmentIterator>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, SegmentPrimitive>>;
}  // namespace

struct SegmentSearch::Impl {
    std::vector<Segment> segments;
    std::vector<label> index;
    SegmentTree tree;
};

SegmentSearch::SegmentSearch(std::span<const std::array<Vec3, 2>> segments) : impl_(std::make_unique<Impl>()) {
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const Segment seg(point(segments[i][0]), point(segments[i][1]));
        if (seg.is_degenerate()) continue;
        impl_->segments.push_back(seg);
        impl_->index.push_back(static_cast<label>(i));
    }
    if (impl_->segments.empty()) return;
    impl_->tree.insert(impl_->segments.cbegin(), impl_->segments.cend());
    impl_->tree.build();
    impl_->tree.accelerate_distance_queries();
}

SegmentSearch::~SegmentSearch() = default;
SegmentSearch::SegmentSearch(SegmentSearch&&) noexcept = default;
SegmentSearch& SegmentSearch::operator=(SegmentSearch&&) noexcept = default;

bool SegmentSearch::empty() const { return impl_->segments.empty(); }

std::optional<TriangleHit> SegmentSearch::nearest(const Vec3& x) const {
    if (empty()) return std::nullopt;
    const auto [p, it] = impl_->tree.closest_point_and_primitive(point(x));
    const Vec3 q = vec(p);
    return TriangleHit{q, impl_->index[static_cast<std::size_t>(it - impl_->segments.cbegin())], mag(q - x)};
}

}  // namespace froude
