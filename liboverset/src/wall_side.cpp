#include "froude/overset/wall_side.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

namespace froude::overset {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point point(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

scalar angle(const Vec3& a, const Vec3& b) {
    const scalar ma = mag(a), mb = mag(b);
    if (ma == 0 || mb == 0) return 0;
    return std::acos(std::clamp(dot(a, b) / (ma * mb), -1.0, 1.0));
}
}  // namespace

struct WallSide::Impl {
    std::vector<Triangle> triangles;
    std::vector<std::array<label, 3>> vertices;  ///< per triangle: vertex ids (mesh points, then face centres)
    std::vector<Vec3> face_normal;               ///< per triangle, unit
    std::vector<Vec3> vertex_normal;             ///< angle-weighted, per vertex id
    std::map<std::pair<label, label>, Vec3> edge_normal;
    Tree tree;
};

WallSide::WallSide(const PolyMesh& mesh, std::span<const label> wall_faces) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    const auto pts = mesh.points();
    std::vector<Vec3> xs(pts.begin(), pts.end());
    for (const label f : wall_faces) {
        const auto face = mesh.face(f);
        const label centre = static_cast<label>(xs.size());
        xs.push_back(mesh.face_centres()[static_cast<std::size_t>(f)]);
        for (std::size_t i = 0; i < face.size(); ++i) {
            const std::array<label, 3> v{face[i], face[(i + 1) % face.size()], face.size() == 3 ? face[(i + 2) % 3] : centre};
            const Vec3 n = cross(xs[static_cast<std::size_t>(v[1])] - xs[static_cast<std::size_t>(v[0])],
                                 xs[static_cast<std::size_t>(v[2])] - xs[static_cast<std::size_t>(v[0])]);
            if (mag(n) <= 0) continue;
            m.vertices.push_back(v);
            m.face_normal.push_back(n / mag(n));
            m.triangles.emplace_back(point(xs[static_cast<std::size_t>(v[0])]), point(xs[static_cast<std::size_t>(v[1])]),
                                     point(xs[static_cast<std::size_t>(v[2])]));
            if (face.size() == 3) break;
        }
    }
    m.vertex_normal.assign(xs.size(), Vec3{});
    for (std::size_t t = 0; t < m.vertices.size(); ++t) {
        const auto& v = m.vertices[t];
        for (int i = 0; i < 3; ++i) {
            const Vec3& a = xs[static_cast<std::size_t>(v[static_cast<std::size_t>(i)])];
            const Vec3& b = xs[static_cast<std::size_t>(v[static_cast<std::size_t>((i + 1) % 3)])];
            const Vec3& c = xs[static_cast<std::size_t>(v[static_cast<std::size_t>((i + 2) % 3)])];
            m.vertex_normal[static_cast<std::size_t>(v[static_cast<std::size_t>(i)])] += angle(b - a, c - a) * m.face_normal[t];
            const label e0 = std::min(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>((i + 1) % 3)]);
            const label e1 = std::max(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>((i + 1) % 3)]);
            m.edge_normal[{e0, e1}] += m.face_normal[t];
        }
    }
    if (m.triangles.empty()) return;
    m.tree.insert(m.triangles.cbegin(), m.triangles.cend());
    m.tree.accelerate_distance_queries();
}

WallSide::~WallSide() = default;

scalar WallSide::signed_distance(const Vec3& x) const {
    const Impl& m = *impl_;
    if (m.triangles.empty()) return -std::numeric_limits<scalar>::infinity();
    const auto [q, it] = m.tree.closest_point_and_primitive(point(x));
    const auto t = static_cast<std::size_t>(it - m.triangles.cbegin());
    const Vec3 p = vec(q);
    const scalar d = mag(x - p);
    // Where on the triangle the nearest point lies (barycentric coordinates): inside, on an edge
    // or at a vertex, and the pseudo-normal of that feature.
    const Triangle& tri = m.triangles[t];
    const Vec3 a = vec(tri.vertex(0)), b = vec(tri.vertex(1)), c = vec(tri.vertex(2));
    const Vec3 n = cross(b - a, c - a);
    const scalar n2 = dot(n, n);
    const scalar l0 = dot(cross(b - p, c - p), n) / n2, l1 = dot(cross(c - p, a - p), n) / n2, l2 = 1.0 - l0 - l1;
    const std::array<scalar, 3> l{l0, l1, l2};
    constexpr scalar eps = 1e-9;
    const auto& v = m.vertices[t];
    Vec3 normal = m.face_normal[t];
    int n_zero = 0;
    for (const scalar li : l) n_zero += li < eps ? 1 : 0;
    if (n_zero >= 2) {
        for (std::size_t i = 0; i < 3; ++i)
            if (l[i] >= eps) normal = m.vertex_normal[static_cast<std::size_t>(v[i])];
    } else if (n_zero == 1) {
        for (std::size_t i = 0; i < 3; ++i) {
            if (l[i] >= eps) continue;  // the edge opposite vertex i
            const label e0 = v[(i + 1) % 3], e1 = v[(i + 2) % 3];
            normal = m.edge_normal.at({std::min(e0, e1), std::max(e0, e1)});
        }
    }
    return dot(x - p, normal) > 0 ? d : -d;
}

}  // namespace froude::overset
